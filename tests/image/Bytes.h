#pragma once
// Building binary test files byte by byte (headers of image formats written by hand, so the
// readers are checked against the format's definition and not against our own writers).

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <string>

namespace bimesh::test {

class Bytes {
public:
  explicit Bytes(bool bigEndian = false) : big_(bigEndian) {}

  template <class T>
  Bytes& put(T v) {
    char b[sizeof(T)];
    std::memcpy(b, &v, sizeof(T));
    if (big_) std::reverse(b, b + sizeof(T));
    data.append(b, sizeof(T));
    return *this;
  }
  // Writes v at a byte offset, growing the buffer with zeros when needed.
  template <class T>
  Bytes& at(std::size_t offset, T v) {
    if (data.size() < offset + sizeof(T)) data.resize(offset + sizeof(T), '\0');
    char b[sizeof(T)];
    std::memcpy(b, &v, sizeof(T));
    if (big_) std::reverse(b, b + sizeof(T));
    std::memcpy(data.data() + offset, b, sizeof(T));
    return *this;
  }
  Bytes& text(const std::string& s) {
    data += s;
    return *this;
  }
  Bytes& textAt(std::size_t offset, const std::string& s) {
    if (data.size() < offset + s.size()) data.resize(offset + s.size(), '\0');
    std::memcpy(data.data() + offset, s.data(), s.size());
    return *this;
  }
  Bytes& pad(std::size_t size) {
    if (data.size() < size) data.resize(size, '\0');
    return *this;
  }

  std::string data;

private:
  bool big_;
};

}  // namespace bimesh::test
