#include <bimesh/io/MeshIO.h>

#include "io/Formats.h"
#include "io/ImageFormats.h"
#include "io/MoleculeFormats.h"
#include "util/Text.h"

#include <bimesh/image/ImageVolume.h>
#include <bimesh/mesh/SurfaceMesh.h>
#include <bimesh/mesh/TetMesh.h>
#include <bimesh/molecule/Molecule.h>

#include <fstream>

namespace bimesh {
namespace {

using io::MeshArrays;

constexpr DataKinds kMeshKinds = DataKind::Surface | DataKind::TetMesh;
constexpr DataKinds kSurface = kinds(DataKind::Surface);
constexpr DataKinds kImage = kinds(DataKind::Image);
constexpr DataKinds kMolecule = kinds(DataKind::Molecule);

const std::vector<FormatInfo> kFormats = {
    {"OFF", {".off"}, kSurface, kSurface},
    {"PLY", {".ply"}, kSurface, kSurface},
    {"STL", {".stl"}, kSurface, kSurface},
    {"Wavefront OBJ", {".obj"}, kSurface, kSurface},
    {"VTK legacy", {".vtk"}, kMeshKinds | kImage, kMeshKinds},
    {"VTK XML unstructured grid", {".vtu"}, kMeshKinds, kMeshKinds},
    {"VTK XML polydata", {".vtp"}, kSurface, kSurface},
    {"Gmsh MSH", {".msh"}, kMeshKinds, kMeshKinds},
    {"Medit / MCell mesh", {".mesh"}, kMeshKinds, kMeshKinds},
    {"TetGen", {".node", ".ele", ".face"}, kMeshKinds, kMeshKinds},
    {"MRC/CCP4 map", {".mrc", ".map", ".ccp4"}, kImage, kImage},
    {"NIfTI", {".nii", ".nii.gz"}, kImage, kImage},
    {"MetaImage", {".mha", ".mhd"}, kImage, kImage},
    {"VTK XML image data", {".vti"}, kImage, kImage},
    {"TIFF stack", {".tif", ".tiff"}, kImage, 0},
    {"DICOM", {".dcm"}, kImage, 0},
    {"PDB", {".pdb", ".ent", ".pdb.gz", ".ent.gz"}, kMolecule, 0},
    {"PQR", {".pqr"}, kMolecule, 0},
    {"mmCIF", {".cif", ".mmcif", ".cif.gz", ".mmcif.gz"}, kMolecule, 0},
};

// ".nii.gz" and ".cif.gz" count as one extension.
std::string extensionOf(const std::filesystem::path& path) {
  std::string ext = util::lower(path.extension().string());
  if (ext == ".gz") ext = util::lower(path.stem().extension().string()) + ext;
  return ext;
}

std::string knownExtensions() {
  std::string out;
  for (const FormatInfo& f : kFormats)
    for (const std::string& e : f.extensions) out += (out.empty() ? "" : " ") + e;
  return out;
}

MeshArrays readArrays(const std::filesystem::path& path, const FormatInfo& format, std::string& formatName) {
  const std::string name = io::displayName(path);
  const std::string ext = extensionOf(path);
  formatName = format.name;
  if (ext == ".vtu" || ext == ".vtp") return io::readVtkXml(path);
  if (ext == ".node" || ext == ".ele" || ext == ".face") {
    auto base = path;
    base.replace_extension();
    return io::readTetgen(base);
  }
  const std::string bytes = io::readWholeFile(path);
  if (ext == ".off") return io::readOff(bytes, name);
  if (ext == ".ply") return io::readPly(bytes, name);
  if (ext == ".stl") return io::readStl(bytes, name);
  if (ext == ".obj") return io::readObj(bytes, name);
  if (ext == ".vtk") return io::readVtkLegacy(bytes, name);
  if (ext == ".msh") return io::readGmsh(bytes, name);
  if (ext == ".mesh") {
    if (io::looksLikeMcellMesh(bytes)) {
      formatName = "MCell mesh";
      return io::readMcellMesh(bytes, name);
    }
    formatName = "Medit mesh";
    return io::readMedit(bytes, name);
  }
  io::failInput(name, "no reader for this format");
}

Data toData(MeshArrays&& m, const std::string& file, std::vector<std::string>& warnings) {
  io::checkIndices(m, file);
  if (!m.tets.empty()) {
    auto mesh = std::make_shared<TetMesh>();
    mesh->points = std::move(m.points);
    mesh->tets = std::move(m.tets);
    mesh->regions = std::move(m.tetRegions);
    mesh->faces = std::move(m.triangles);
    mesh->faceMarkers = std::move(m.triangleMarkers);
    if (mesh->faceMarkers.empty()) mesh->faceMarkers.assign(mesh->faces.size(), kMarkerStructureSurface);
    validateTetMesh(*mesh, file);
    if (orientPositively(*mesh))
      warnings.push_back("most tetrahedra were negatively oriented; all were flipped to bimesh's positive convention");
    if (mesh->faces.empty()) ensureBoundaryFaces(*mesh);
    return Data(std::shared_ptr<const TetMesh>(std::move(mesh)));
  }
  if (m.triangles.empty()) io::failInput(file, "the file holds no triangles or tetrahedra");
  TriangleArrays arrays{std::move(m.points), std::move(m.triangles)};
  SurfaceBuildReport report;
  auto mesh = std::make_shared<SurfaceMesh>();
  buildSurfaceMesh(arrays, *mesh, &report);
  if (report.droppedDegenerate)
    warnings.push_back(std::to_string(report.droppedDegenerate) + " triangles that repeat a vertex were dropped");
  if (report.flippedFaces)
    warnings.push_back("the orientation is inconsistent: " + std::to_string(report.flippedFaces) +
                       " faces are turned against their neighbours (surface.orient makes it consistent)");
  if (report.duplicatedVertices)
    warnings.push_back("the surface is not a 2-manifold (non-manifold edges or vertices, or repeated faces): " +
                       std::to_string(report.duplicatedVertices) +
                       " vertex copies hold those faces (surface.repair fixes such meshes)");
  if (report.unreferencedVertices)
    warnings.push_back(std::to_string(report.unreferencedVertices) + " vertices are used by no triangle");
  return Data(std::shared_ptr<const SurfaceMesh>(std::move(mesh)));
}

// The first bytes of a file, to tell formats that share an extension apart.
std::string headOf(const std::filesystem::path& path, std::size_t n) {
  std::ifstream in(path, std::ios::binary);
  std::string head(n, '\0');
  in.read(head.data(), std::streamsize(n));
  head.resize(std::size_t(std::max<std::streamsize>(in.gcount(), 0)));
  return head;
}

ReadResult imageResult(io::ImageRead&& read, std::string format) {
  ReadResult r;
  r.format = std::move(format);
  r.warnings = std::move(read.warnings);
  r.data = Data(std::shared_ptr<const ImageVolume>(std::make_shared<ImageVolume>(std::move(read.image))));
  return r;
}

// Images and molecules; false for the mesh formats.
bool readImageOrMolecule(const std::filesystem::path& path, const FormatInfo& format, ReadResult& result) {
  const std::string name = io::displayName(path);
  const std::string ext = extensionOf(path);
  if (ext == ".mrc" || ext == ".map" || ext == ".ccp4") result = imageResult(io::readMrc(path), format.name);
  else if (ext == ".nii" || ext == ".nii.gz") result = imageResult(io::readNifti(path), format.name);
  else if (ext == ".mha" || ext == ".mhd") result = imageResult(io::readMetaImage(path), format.name);
  else if (ext == ".vti") result = imageResult(io::readVtkImageXml(path), format.name);
  else if (ext == ".tif" || ext == ".tiff") result = imageResult(io::readTiff(path), format.name);
  else if (ext == ".dcm") result = imageResult(io::readDicom(path), format.name);
  else if (ext == ".vtk" && io::isVtkLegacyImage(headOf(path, 512)))
    result = imageResult(io::readVtkLegacyImage(io::readWholeFile(path), name), "VTK legacy structured points");
  else if (accepts(format.reads, DataKind::Molecule)) {
    const std::string bytes = io::readMaybeGzipped(path);
    io::MoleculeRead read = format.name == "PQR" ? io::readPqr(bytes, name)
                            : format.name == "PDB" ? io::readPdb(bytes, name)
                                                   : io::readMmcif(bytes, name);
    result.format = format.name;
    result.warnings = std::move(read.warnings);
    result.data = Data(std::shared_ptr<const Molecule>(std::make_shared<Molecule>(std::move(read.molecule))));
  } else {
    return false;
  }
  return true;
}

void writeImage(const std::filesystem::path& path, const std::string& ext, const ImageVolume& image) {
  if (ext == ".mrc" || ext == ".map" || ext == ".ccp4") io::writeMrc(path, image);
  else if (ext == ".nii" || ext == ".nii.gz") io::writeNifti(path, image);
  else if (ext == ".mha" || ext == ".mhd") io::writeMetaImage(path, image);
  else if (ext == ".vti") io::writeVtkImageXml(path, image);
}

}  // namespace

const std::vector<FormatInfo>& fileFormats() { return kFormats; }

void writeFileAtomically(const std::filesystem::path& path, std::string_view bytes) {
  io::writeFileAtomically(path, bytes);
}

const FormatInfo* formatForPath(const std::filesystem::path& path) {
  const std::string ext = extensionOf(path);
  for (const FormatInfo& f : kFormats)
    for (const std::string& e : f.extensions)
      if (e == ext) return &f;
  return nullptr;
}

ReadResult readFile(const std::filesystem::path& path) {
  const std::string name = io::displayName(path);
  ReadResult result;
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) {
    std::string formatName;
    io::ImageRead image = io::readImageFolder(path, formatName);
    return imageResult(std::move(image), formatName);
  }
  const FormatInfo* format = formatForPath(path);
  if (!format)
    io::failInput(name, "unknown file type '" + path.extension().string() + "' (bimesh reads " + knownExtensions() +
                            ", and folders of DICOM or TIFF slices)");
  if (readImageOrMolecule(path, *format, result)) return result;
  MeshArrays arrays = readArrays(path, *format, result.format);
  result.warnings = std::move(arrays.warnings);
  result.data = toData(std::move(arrays), name, result.warnings);
  return result;
}

bool canWrite(const std::filesystem::path& path, DataKind kind) {
  const FormatInfo* f = formatForPath(path);
  return f && accepts(f->writes, kind);
}

void writeFile(const std::filesystem::path& path, const Data& data, const WriteOptions& options) {
  const std::string name = io::displayName(path);
  const FormatInfo* format = formatForPath(path);
  if (!format) throw InputError(name + ": unknown file type '" + path.extension().string() + "' (bimesh writes " + knownExtensions() + ")");
  if (!accepts(format->writes, data.kind()))
    throw InputError(name + ": the " + format->name + " format cannot hold a " + toString(data.kind()) +
                     (data.kind() == DataKind::TetMesh ? " (save it as .vtu, .vtk, .msh, .mesh or .node, or convert its boundary)" : ""));
  const std::string ext = extensionOf(path);
  if (auto image = data.get<ImageVolume>()) return writeImage(path, ext, *image);
  MeshArrays m;
  if (auto s = data.get<SurfaceMesh>()) m = io::arraysOf(*s);
  else if (auto t = data.get<TetMesh>()) m = io::arraysOf(*t);
  using Enc = WriteOptions::Encoding;
  const bool binary = options.encoding == Enc::Binary;
  const bool text = options.encoding == Enc::Text;
  if (ext == ".vtu" || ext == ".vtp") return io::writeVtkXml(path, m);
  if (ext == ".node" || ext == ".ele" || ext == ".face") {
    auto base = path;
    base.replace_extension();
    return io::writeTetgen(base, m);
  }
  std::string bytes;
  if (ext == ".off") bytes = io::writeOff(m);
  else if (ext == ".ply") bytes = io::writePly(m, !text);
  else if (ext == ".stl") bytes = io::writeStl(m, !text);
  else if (ext == ".obj") bytes = io::writeObj(m);
  else if (ext == ".vtk") bytes = io::writeVtkLegacy(m, binary);
  else if (ext == ".msh") bytes = io::writeGmsh(m, options.mshVersion);
  else if (ext == ".mesh") bytes = io::writeMedit(m);
  io::writeFileAtomically(path, bytes);
}

}  // namespace bimesh
