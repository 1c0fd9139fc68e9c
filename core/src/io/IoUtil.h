#pragma once
// Internals shared by the format readers and writers.

#include <bimesh/core/Error.h>
#include <bimesh/core/Geometry.h>
#include <bimesh/mesh/SurfaceMesh.h>
#include <bimesh/mesh/TetMesh.h>

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

namespace bimesh::io {

// What every mesh reader produces and every mesh writer takes.
struct MeshArrays {
  std::vector<Vec3> points;
  std::vector<Triangle> triangles;
  std::vector<std::int32_t> triangleMarkers;  // empty or one per triangle
  std::vector<Tet> tets;
  std::vector<std::int32_t> tetRegions;       // empty or one per tet
  std::vector<std::string> warnings;
};

// The whole file in memory. Throws InputError for missing, unreadable or empty files.
std::string readWholeFile(const std::filesystem::path& path);
// A gzip file decompressed (or the plain file when it is not compressed).
std::string readMaybeGzipped(const std::filesystem::path& path);

// Writes `bytes` to a temporary file next to `path`, flushes it to disk and renames it over
// `path`, so readers never see a partial file. Throws Error(Failure) naming the path.
void writeFileAtomically(const std::filesystem::path& path, std::string_view bytes);
// For writers that need a file name (VTK): `write` writes to the temporary path given.
void writeFileAtomically(const std::filesystem::path& path,
                         const std::function<void(const std::filesystem::path& tmp)>& write);

std::string displayName(const std::filesystem::path& path);

[[noreturn]] void failInput(const std::string& file, const std::string& message);

// Whitespace-separated tokens with line numbers for messages. `comment` starts a comment that
// runs to the end of the line (0 for none).
class TextScanner {
public:
  TextScanner(std::string_view text, std::string file, char comment = 0);

  // Skips whitespace and comments; true when nothing is left.
  bool atEnd();
  // The next token; throws "unexpected end of file" when none is left.
  std::string_view token();
  // The next token, or empty at the end.
  std::string_view tryToken();
  // The next token without consuming it (empty at the end).
  std::string_view peek();
  // True when the current line holds another token (comments excluded).
  bool moreOnLine();
  // Skips the rest of the current line.
  void skipLine();
  // The rest of the current line, trimmed, and moves to the next line.
  std::string_view restOfLine();

  double real();
  std::int64_t integer();
  // An integer in [lo, hi]; `what` names the value in the message ("vertex count").
  std::int64_t integer(std::int64_t lo, std::int64_t hi, const char* what);
  // A count: non-negative, and plausible for the file size (each item takes at least
  // `minBytesPerItem` bytes), so that a corrupt count cannot make us allocate gigabytes.
  std::size_t count(const char* what, std::size_t minBytesPerItem);
  // Reads a keyword and fails unless it is `expected`.
  void expect(std::string_view expected);

  std::size_t line() const { return line_; }
  std::size_t offset() const { return pos_; }
  void seek(std::size_t offset);
  std::size_t size() const { return text_.size(); }
  const std::string& file() const { return file_; }
  [[noreturn]] void fail(const std::string& message) const;

private:
  void skipSpace(bool stopAtNewline);
  std::string_view text_;
  std::string file_;
  char comment_;
  std::size_t pos_ = 0;
  std::size_t line_ = 1;
};

// Reads fixed-size values from binary data with bounds checks.
class BinaryReader {
public:
  BinaryReader(std::string_view data, std::string file, std::size_t offset, bool bigEndian)
      : data_(data), file_(std::move(file)), pos_(offset), bigEndian_(bigEndian) {}

  template <class T>
  T read(const char* what) {
    need(sizeof(T), what);
    T v;
    char buf[sizeof(T)];
    std::memcpy(buf, data_.data() + pos_, sizeof(T));
    if (bigEndian_) std::reverse(buf, buf + sizeof(T));
    std::memcpy(&v, buf, sizeof(T));
    pos_ += sizeof(T);
    return v;
  }
  void need(std::size_t bytes, const char* what) const;
  void skip(std::size_t bytes, const char* what) {
    need(bytes, what);
    pos_ += bytes;
  }
  std::size_t offset() const { return pos_; }
  std::size_t remaining() const { return data_.size() - pos_; }
  void setBigEndian(bool b) { bigEndian_ = b; }
  const std::string& file() const { return file_; }
  [[noreturn]] void fail(const std::string& message) const;

private:
  std::string_view data_;
  std::string file_;
  std::size_t pos_;
  bool bigEndian_;
};

// Appends values to an output buffer (writers build files in memory, then write atomically).
class ByteWriter {
public:
  explicit ByteWriter(bool bigEndian = false) : bigEndian_(bigEndian) {}
  template <class T>
  void put(T v) {
    char buf[sizeof(T)];
    std::memcpy(buf, &v, sizeof(T));
    if (bigEndian_) std::reverse(buf, buf + sizeof(T));
    out.append(buf, sizeof(T));
  }
  void text(std::string_view s) { out.append(s); }
  void number(double v);
  void number(std::int64_t v);
  void number(int v) { number(std::int64_t(v)); }
  void number(std::size_t v) { number(std::int64_t(v)); }
  std::string out;

private:
  bool bigEndian_;
};

// Checks that a coordinate is finite; fails naming the vertex.
inline void checkFinite(const Vec3& p, std::size_t vertex, const TextScanner& s) {
  if (!p.allFinite())
    s.fail("vertex " + std::to_string(vertex) + " has a coordinate that is not a finite number");
}
void checkFinite(const Vec3& p, std::size_t vertex, const std::string& file);

// Index checks for faces and tets against the vertex count.
void checkIndices(const MeshArrays& m, const std::string& file);

// Splits a polygon into a triangle fan (appending to `out`); false when it has < 3 vertices.
bool fanTriangulate(const std::vector<std::int32_t>& polygon, std::vector<Triangle>& out);

// Merges exactly coinciding points (STL facets): fills `index` with the merged index of each.
std::vector<Vec3> mergeExactDuplicates(const std::vector<Vec3>& points, std::vector<std::int32_t>& index);

// Conversions between the arrays and the document types.
MeshArrays arraysOf(const SurfaceMesh& mesh);
MeshArrays arraysOf(const TetMesh& mesh);

}  // namespace bimesh::io
