#pragma once
// The format readers and writers, one pair per file format. Readers take the file's bytes and
// its name (for messages); writers return the bytes to write (MeshIO writes them atomically).

#include "io/IoUtil.h"

#include <filesystem>
#include <string>
#include <string_view>

namespace bimesh::io {

MeshArrays readOff(std::string_view bytes, const std::string& file);
std::string writeOff(const MeshArrays& mesh);

MeshArrays readPly(std::string_view bytes, const std::string& file);
std::string writePly(const MeshArrays& mesh, bool binary);

MeshArrays readStl(std::string_view bytes, const std::string& file);
std::string writeStl(const MeshArrays& mesh, bool binary);

MeshArrays readObj(std::string_view bytes, const std::string& file);
std::string writeObj(const MeshArrays& mesh);

// MCell / meshalyzer text surfaces: "Vertex id x y z" and "Face id a b c".
bool looksLikeMcellMesh(std::string_view bytes);
MeshArrays readMcellMesh(std::string_view bytes, const std::string& file);

// Medit (INRIA) ASCII .mesh.
MeshArrays readMedit(std::string_view bytes, const std::string& file);
std::string writeMedit(const MeshArrays& mesh);

// VTK legacy .vtk (POLYDATA or UNSTRUCTURED_GRID, ASCII or binary, 4.x and 5.1 layouts).
MeshArrays readVtkLegacy(std::string_view bytes, const std::string& file);
std::string writeVtkLegacy(const MeshArrays& mesh, bool binary);

// VTK XML .vtu and .vtp through VTK's own readers and writers.
MeshArrays readVtkXml(const std::filesystem::path& path);
void writeVtkXml(const std::filesystem::path& path, const MeshArrays& mesh);

// Gmsh .msh 2.2 and 4.1, ASCII or binary.
MeshArrays readGmsh(std::string_view bytes, const std::string& file);
std::string writeGmsh(const MeshArrays& mesh, const std::string& version);

// TetGen .node/.ele/.face: `base` is the path without extension.
MeshArrays readTetgen(const std::filesystem::path& base);
void writeTetgen(const std::filesystem::path& base, const MeshArrays& mesh);

}  // namespace bimesh::io
