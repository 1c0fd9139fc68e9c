#pragma once
// Face selections written as text: what the GUI saves and what users type on the command line.

#include <bimesh/mesh/SurfaceMesh.h>

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace bimesh {

// Face ids from a JSON array ([3, 4, 17]), a JSON object with a "faces" array, or plain numbers
// separated by spaces, commas or line breaks, where "10-20" is a range. Lines starting with '#'
// are comments. Throws InputError naming `source` and the offending word.
std::vector<std::int32_t> parseFaceList(std::string_view text, const std::string& source);
std::vector<std::int32_t> readFaceList(const std::filesystem::path& path);

// A mask over the faces of `mesh`; throws InputError when an id is not a face of it.
std::vector<char> faceMask(const SurfaceMesh& mesh, const std::vector<std::int32_t>& faces, const std::string& source);

}  // namespace bimesh
