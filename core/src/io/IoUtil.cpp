#include "io/IoUtil.h"

#include "util/Text.h"

#include <zlib.h>

#include <atomic>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <fcntl.h>
#include <fstream>
#include <sys/stat.h>
#include <unistd.h>
#include <unordered_map>

namespace bimesh::io {

std::string displayName(const std::filesystem::path& path) { return path.string(); }

void failInput(const std::string& file, const std::string& message) {
  throw InputError(file + ": " + message);
}

std::string readWholeFile(const std::filesystem::path& path) {
  const std::string name = displayName(path);
  std::error_code ec;
  const auto status = std::filesystem::status(path, ec);
  if (ec || !std::filesystem::exists(status)) failInput(name, "no such file");
  if (std::filesystem::is_directory(status)) failInput(name, "is a folder, not a file");
  std::ifstream in(path, std::ios::binary);
  if (!in) failInput(name, std::string("cannot be opened: ") + std::strerror(errno));
  in.seekg(0, std::ios::end);
  const std::streamoff size = in.tellg();
  if (size < 0) failInput(name, "cannot be read");
  if (size == 0) failInput(name, "is empty");
  std::string bytes(std::size_t(size), '\0');
  in.seekg(0);
  in.read(bytes.data(), size);
  if (in.gcount() != size) failInput(name, "could not be read completely");
  return bytes;
}

std::string readMaybeGzipped(const std::filesystem::path& path) {
  std::string raw = readWholeFile(path);
  if (raw.size() < 2 || static_cast<unsigned char>(raw[0]) != 0x1f || static_cast<unsigned char>(raw[1]) != 0x8b)
    return raw;
  z_stream zs{};
  if (inflateInit2(&zs, 15 + 32) != Z_OK) failInput(displayName(path), "cannot start gzip decompression");
  std::string out;
  out.resize(std::max<std::size_t>(raw.size() * 4, 1 << 16));
  zs.next_in = reinterpret_cast<Bytef*>(raw.data());
  zs.avail_in = uInt(raw.size());
  int rc = Z_OK;
  while (true) {
    if (zs.total_out >= out.size()) out.resize(out.size() * 2);
    zs.next_out = reinterpret_cast<Bytef*>(out.data() + zs.total_out);
    zs.avail_out = uInt(out.size() - zs.total_out);
    rc = inflate(&zs, Z_NO_FLUSH);
    if (rc == Z_STREAM_END) {
      // Concatenated gzip members continue after the first one.
      if (zs.avail_in == 0) break;
      if (inflateReset(&zs) != Z_OK) break;
      continue;
    }
    if (rc != Z_OK && rc != Z_BUF_ERROR) break;
    if (rc == Z_BUF_ERROR && zs.avail_in == 0) break;
  }
  const bool complete = rc == Z_STREAM_END;
  out.resize(zs.total_out);
  inflateEnd(&zs);
  if (!complete) failInput(displayName(path), "the gzip data is truncated or corrupt");
  return out;
}

namespace {

std::filesystem::path temporaryPathFor(const std::filesystem::path& path) {
  static std::atomic<unsigned> counter{0};
  const auto dir = path.has_parent_path() ? path.parent_path() : std::filesystem::path(".");
  return dir / ("." + path.filename().string() + ".tmp-" + std::to_string(::getpid()) + "-" +
                std::to_string(counter++));
}

[[noreturn]] void failWrite(const std::filesystem::path& path, const std::string& why) {
  throw Error(Error::Kind::Failure, "cannot write " + displayName(path) + ": " + why);
}

void syncAndRename(const std::filesystem::path& tmp, const std::filesystem::path& path) {
  const int fd = ::open(tmp.c_str(), O_RDONLY);
  if (fd >= 0) {
    ::fsync(fd);
    ::close(fd);
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    const std::string why = std::strerror(errno);
    std::error_code ec;
    std::filesystem::remove(tmp, ec);
    failWrite(path, why);
  }
}

}  // namespace

void writeFileAtomically(const std::filesystem::path& path, std::string_view bytes) {
  const auto tmp = temporaryPathFor(path);
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (fd < 0) failWrite(path, std::strerror(errno));
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0) {
      if (errno == EINTR) continue;
      const std::string why = std::strerror(errno);
      ::close(fd);
      std::error_code ec;
      std::filesystem::remove(tmp, ec);
      failWrite(path, why);
    }
    done += std::size_t(n);
  }
  if (::fsync(fd) != 0 || ::close(fd) != 0) {
    const std::string why = std::strerror(errno);
    std::error_code ec;
    std::filesystem::remove(tmp, ec);
    failWrite(path, why);
  }
  // Keep the permissions a new file would get (umask), not our 0644.
  syncAndRename(tmp, path);
}

void writeFileAtomically(const std::filesystem::path& path,
                         const std::function<void(const std::filesystem::path& tmp)>& write) {
  const auto tmp = temporaryPathFor(path);
  try {
    write(tmp);
  } catch (...) {
    std::error_code ec;
    std::filesystem::remove(tmp, ec);
    throw;
  }
  std::error_code ec;
  if (!std::filesystem::exists(tmp, ec)) failWrite(path, "the writer produced no file");
  syncAndRename(tmp, path);
}

// ---------------------------------------------------------------------------------------------

TextScanner::TextScanner(std::string_view text, std::string file, char comment)
    : text_(text), file_(std::move(file)), comment_(comment) {}

void TextScanner::fail(const std::string& message) const {
  throw InputError(file_ + ": line " + std::to_string(line_) + ": " + message);
}

void TextScanner::skipSpace(bool stopAtNewline) {
  while (pos_ < text_.size()) {
    const char c = text_[pos_];
    if (c == '\n') {
      if (stopAtNewline) return;
      ++line_;
      ++pos_;
    } else if (c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v') {
      ++pos_;
    } else if (comment_ && c == comment_) {
      while (pos_ < text_.size() && text_[pos_] != '\n') ++pos_;
    } else {
      return;
    }
  }
}

bool TextScanner::atEnd() {
  skipSpace(false);
  return pos_ >= text_.size();
}

std::string_view TextScanner::tryToken() {
  skipSpace(false);
  const std::size_t start = pos_;
  while (pos_ < text_.size()) {
    const char c = text_[pos_];
    if (c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v' || (comment_ && c == comment_))
      break;
    ++pos_;
  }
  return text_.substr(start, pos_ - start);
}

std::string_view TextScanner::token() {
  std::string_view t = tryToken();
  if (t.empty()) fail("unexpected end of file (the file is truncated or a count in it is wrong)");
  return t;
}

std::string_view TextScanner::peek() {
  const std::size_t pos = pos_, line = line_;
  std::string_view t = tryToken();
  pos_ = pos;
  line_ = line;
  return t;
}

bool TextScanner::moreOnLine() {
  skipSpace(true);
  return pos_ < text_.size() && text_[pos_] != '\n';
}

void TextScanner::skipLine() {
  while (pos_ < text_.size() && text_[pos_] != '\n') ++pos_;
  if (pos_ < text_.size()) {
    ++pos_;
    ++line_;
  }
}

std::string_view TextScanner::restOfLine() {
  const std::size_t start = pos_;
  while (pos_ < text_.size() && text_[pos_] != '\n') ++pos_;
  std::string_view rest = text_.substr(start, pos_ - start);
  if (pos_ < text_.size()) {
    ++pos_;
    ++line_;
  }
  return util::trim(rest);
}

namespace {
std::string shown(std::string_view t) {
  std::string s(t.substr(0, 40));
  for (char& c : s)
    if (static_cast<unsigned char>(c) < 32 || static_cast<unsigned char>(c) > 126) c = '?';
  return s;
}
}  // namespace

double TextScanner::real() {
  const std::string_view t = token();
  double v;
  if (!util::parseDouble(t, v)) fail("expected a number, found '" + shown(t) + "'");
  return v;
}

std::int64_t TextScanner::integer() {
  const std::string_view t = token();
  std::int64_t v;
  if (!util::parseInt(t, v)) fail("expected an integer, found '" + shown(t) + "'");
  return v;
}

std::int64_t TextScanner::integer(std::int64_t lo, std::int64_t hi, const char* what) {
  const std::int64_t v = integer();
  if (v < lo || v > hi)
    fail(std::string(what) + " " + std::to_string(v) + " is out of range [" + std::to_string(lo) + ", " +
         std::to_string(hi) + "]");
  return v;
}

std::size_t TextScanner::count(const char* what, std::size_t minBytesPerItem) {
  const std::int64_t v = integer();
  if (v < 0) fail(std::string(what) + " is negative (" + std::to_string(v) + ")");
  if (minBytesPerItem && std::uint64_t(v) > (text_.size() - pos_) / minBytesPerItem + 1)
    fail(std::string(what) + " is " + std::to_string(v) + ", more than the rest of the file can hold (" +
         std::to_string(text_.size() - pos_) + " bytes): the count is wrong or the file is truncated");
  return std::size_t(v);
}

void TextScanner::expect(std::string_view expected) {
  const std::string_view t = tryToken();
  if (t != expected)
    fail("expected '" + std::string(expected) + "', found " + (t.empty() ? "the end of the file" : "'" + shown(t) + "'"));
}

void TextScanner::seek(std::size_t offset) {
  // Keeps line numbers right when moving forward over text.
  while (pos_ < offset && pos_ < text_.size()) {
    if (text_[pos_] == '\n') ++line_;
    ++pos_;
  }
  pos_ = std::min(offset, text_.size());
}

void BinaryReader::need(std::size_t bytes, const char* what) const {
  if (bytes > data_.size() - pos_)
    fail("the file ends after " + std::to_string(data_.size()) + " bytes, but " + std::to_string(bytes) +
         " more are needed for " + what + " (the file is truncated or a count in it is wrong)");
}

void BinaryReader::fail(const std::string& message) const {
  throw InputError(file_ + ": at byte " + std::to_string(pos_) + ": " + message);
}

void ByteWriter::number(double v) { util::appendDouble(out, v); }
void ByteWriter::number(std::int64_t v) {
  char buf[24];
  auto [p, ec] = std::to_chars(buf, buf + sizeof buf, v);
  out.append(buf, p);
}

void checkFinite(const Vec3& p, std::size_t vertex, const std::string& file) {
  if (!p.allFinite())
    failInput(file, "vertex " + std::to_string(vertex) + " has a coordinate that is not a finite number");
}

void checkIndices(const MeshArrays& m, const std::string& file) {
  const std::int64_t n = std::int64_t(m.points.size());
  for (std::size_t f = 0; f < m.triangles.size(); ++f)
    for (std::int32_t v : m.triangles[f])
      if (v < 0 || v >= n)
        failInput(file, "face " + std::to_string(f) + " refers to vertex " + std::to_string(v) +
                            ", but there are " + std::to_string(n) + " vertices");
  for (std::size_t t = 0; t < m.tets.size(); ++t)
    for (std::int32_t v : m.tets[t])
      if (v < 0 || v >= n)
        failInput(file, "tetrahedron " + std::to_string(t) + " refers to vertex " + std::to_string(v) +
                            ", but there are " + std::to_string(n) + " vertices");
}

bool fanTriangulate(const std::vector<std::int32_t>& polygon, std::vector<Triangle>& out) {
  if (polygon.size() < 3) return false;
  for (std::size_t i = 1; i + 1 < polygon.size(); ++i) out.push_back({polygon[0], polygon[i], polygon[i + 1]});
  return true;
}

std::vector<Vec3> mergeExactDuplicates(const std::vector<Vec3>& points, std::vector<std::int32_t>& index) {
  struct Key {
    std::uint64_t x, y, z;
    bool operator==(const Key&) const = default;
  };
  struct Hash {
    std::size_t operator()(const Key& k) const {
      std::uint64_t h = k.x * 0x9E3779B97F4A7C15ull;
      h ^= k.y + 0x9E3779B97F4A7C15ull + (h << 6) + (h >> 2);
      h ^= k.z + 0x9E3779B97F4A7C15ull + (h << 6) + (h >> 2);
      return std::size_t(h);
    }
  };
  auto bits = [](double d) {
    if (d == 0.0) d = 0.0;  // -0 and +0 are the same point
    std::uint64_t b;
    std::memcpy(&b, &d, sizeof b);
    return b;
  };
  std::unordered_map<Key, std::int32_t, Hash> seen;
  seen.reserve(points.size());
  std::vector<Vec3> out;
  index.resize(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Key k{bits(points[i].x()), bits(points[i].y()), bits(points[i].z())};
    auto [it, inserted] = seen.emplace(k, std::int32_t(out.size()));
    if (inserted) out.push_back(points[i]);
    index[i] = it->second;
  }
  return out;
}

MeshArrays arraysOf(const SurfaceMesh& mesh) {
  TriangleArrays a = toArrays(mesh, true);  // as read: split vertices welded back
  MeshArrays m;
  m.points = std::move(a.points);
  m.triangles = std::move(a.triangles);
  return m;
}

MeshArrays arraysOf(const TetMesh& mesh) {
  MeshArrays m;
  m.points = mesh.points;
  m.tets = mesh.tets;
  m.tetRegions = mesh.regions;
  m.triangles = mesh.faces;
  m.triangleMarkers = mesh.faceMarkers;
  return m;
}

}  // namespace bimesh::io
