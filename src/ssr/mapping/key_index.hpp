// SPDX-License-Identifier: Apache-2.0
#pragma once
// Dense ids for 64-bit keys, 0, 1, 2, ... in the order the keys first appear, cleared in O(1):
// open addressing with Fibonacci hashing and linear probing, at most half full, each slot stamped
// with the use that filled it. Sized by the keys held, not by the lookups, so it stays in cache.
// The voxel filter's voxels and the ray bundles' directions are indexed this way, once per scan.
#include <cstdint>
#include <vector>

namespace ssr::mapping {

class KeyIndex {
 public:
  /// Forgets every key.
  void clear();
  /// The id of `key`; a key not held yet gets the next id, size() before the call. Inline: it
  /// runs once per point of a scan.
  std::uint32_t insert(std::uint64_t key) {
    const std::size_t mask = slots_.size() - 1;
    std::size_t i = home(key);
    while (slots_[i].stamp == stamp_ && slots_[i].key != key) i = (i + 1) & mask;
    if (slots_[i].stamp == stamp_) return slots_[i].id;
    const auto id = static_cast<std::uint32_t>(keys_.size());
    slots_[i] = {key, id, stamp_};
    keys_.push_back(key);
    if (2 * keys_.size() > slots_.size()) grow();
    return id;
  }
  std::size_t size() const { return keys_.size(); }

 private:
  struct Slot {
    std::uint64_t key = 0;
    std::uint32_t id = 0;
    std::uint32_t stamp = 0;  ///< the use that filled it; other slots are empty
  };
  std::size_t home(std::uint64_t key) const {
    return static_cast<std::size_t>((key * 0x9E3779B97F4A7C15ull) >> 32) & (slots_.size() - 1);
  }
  void grow();

  std::vector<std::uint64_t> keys_;  ///< by id
  std::vector<Slot> slots_ = std::vector<Slot>(1024);
  std::uint32_t stamp_ = 1;
};

}  // namespace ssr::mapping
