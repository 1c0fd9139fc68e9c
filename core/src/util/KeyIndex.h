#pragma once
// A hash table from 64-bit keys to dense indices (open addressing, linear probing). Indices are
// handed out in insertion order, so a deterministic insertion order gives deterministic ids.
// Lookups are safe from many threads once insertion is over.

#include <cstdint>
#include <vector>

namespace bimesh::util {

class KeyIndex {
public:
  explicit KeyIndex(std::size_t expected = 16) { rehash(expected * 2 + 16); }

  std::int32_t insert(std::uint64_t key) {
    if (2 * (count_ + 1) > slots_.size()) rehash(slots_.size() * 2);
    std::size_t i = slot(key);
    while (slots_[i].id >= 0) {
      if (slots_[i].key == key) return slots_[i].id;
      i = (i + 1) & mask_;
    }
    slots_[i] = {key, std::int32_t(count_)};
    return std::int32_t(count_++);
  }
  std::int32_t find(std::uint64_t key) const {
    std::size_t i = slot(key);
    while (slots_[i].id >= 0) {
      if (slots_[i].key == key) return slots_[i].id;
      i = (i + 1) & mask_;
    }
    return -1;
  }
  bool contains(std::uint64_t key) const { return find(key) >= 0; }
  std::size_t size() const { return count_; }

private:
  struct Slot {
    std::uint64_t key = 0;
    std::int32_t id = -1;
  };
  std::size_t slot(std::uint64_t key) const {
    key ^= key >> 33;
    key *= 0xff51afd7ed558ccdull;
    key ^= key >> 33;
    return std::size_t(key) & mask_;
  }
  void rehash(std::size_t want) {
    std::size_t n = 16;
    while (n < want) n *= 2;
    std::vector<Slot> old = std::move(slots_);
    slots_.assign(n, Slot{});
    mask_ = n - 1;
    for (const Slot& s : old) {
      if (s.id < 0) continue;
      std::size_t i = slot(s.key);
      while (slots_[i].id >= 0) i = (i + 1) & mask_;
      slots_[i] = s;
    }
  }
  std::vector<Slot> slots_;
  std::size_t mask_ = 0, count_ = 0;
};

}  // namespace bimesh::util
