#pragma once
// Reading and writing every file format bimesh knows, chosen by extension (and content where
// one extension means two formats, as with .mesh). Readers never crash on bad files: they throw
// InputError naming the file, the line or offset where it helps, and the problem. Writers are
// atomic: they write a temporary file next to the target and rename it, so a failed save never
// leaves a half-written file.

#include <bimesh/core/Data.h>

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace bimesh {

struct FormatInfo {
  std::string name;                     // "OFF", "Gmsh MSH"...
  std::vector<std::string> extensions;  // lowercase with the dot: ".off"
  DataKinds reads = 0;                  // kinds this format can be read as
  DataKinds writes = 0;                 // kinds it can be written from
};

// All formats, for file dialogs and `bimesh stages --json`.
const std::vector<FormatInfo>& fileFormats();
// The format for a path by its extension (".nii.gz" counts as one), or null.
const FormatInfo* formatForPath(const std::filesystem::path& path);

struct ReadResult {
  Data data;
  std::string format;                 // name of the format read
  std::vector<std::string> warnings;  // what was odd but could be handled, with counts
};

ReadResult readFile(const std::filesystem::path& path);

struct WriteOptions {
  // Binary where the format has both encodings (PLY, STL, VTK legacy, MSH). Text by default for
  // the text-first formats (OFF, OBJ, VTK legacy, MSH), binary for PLY and STL.
  enum class Encoding { Default, Text, Binary };
  Encoding encoding = Encoding::Default;
  std::string mshVersion = "4.1";  // or "2.2"
};

// Writes data in the format of the path's extension. Throws InputError when the format cannot
// hold this kind of data, and std::runtime_error-based Error when the file cannot be written.
void writeFile(const std::filesystem::path& path, const Data& data, const WriteOptions& options = {});

// Writes any bytes (a report, a pipeline) atomically: temporary file, flush, rename.
void writeFileAtomically(const std::filesystem::path& path, std::string_view bytes);

// Whether a path's format can hold data of this kind.
bool canWrite(const std::filesystem::path& path, DataKind kind);

}  // namespace bimesh
