#pragma once
// Large arrays of the geometry kernel are written once, right after they are allocated. Touching
// fresh 4 KiB pages one by one is expensive (several milliseconds per megabyte in a virtual
// machine); asking for transparent huge pages makes that cost 512 times rarer.

#include <cstddef>
#include <vector>

namespace bimesh::detail {

// Advises the kernel to back [data, data + bytes) with huge pages where it can. A no-op for
// small arrays and where transparent huge pages do not exist.
void adviseHugePages(const void* data, std::size_t bytes);

// v.reserve(n), with the new storage advised before anything touches it.
template <class T, class A>
void reserveHuge(std::vector<T, A>& v, std::size_t n) {
  v.reserve(n);
  adviseHugePages(v.data(), v.capacity() * sizeof(T));
}

// std::vector<T>(n, value), with the storage advised before it is filled.
template <class T>
std::vector<T> filledHuge(std::size_t n, const T& value) {
  std::vector<T> v;
  reserveHuge(v, n);
  v.assign(n, value);
  return v;
}

}  // namespace bimesh::detail
