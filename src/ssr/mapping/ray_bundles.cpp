// SPDX-License-Identifier: Apache-2.0
#include "ssr/mapping/ray_bundles.hpp"

#include <algorithm>
#include <cmath>

namespace ssr::mapping {

namespace {

constexpr double kQuantum = 1 << 30;  // steps per unit of a direction component

// Both components, offset to [0, 2^31], in one word.
std::uint64_t direction_key(const Vec2& u) {
  // Rounds half away from zero; truncation inlines where std::llround is a library call.
  auto bits = [](double c) {
    return static_cast<std::uint64_t>(static_cast<std::int64_t>(c * kQuantum + (c < 0 ? -0.5 : 0.5)) + (1ll << 30));
  };
  return bits(u.x) << 32 | bits(u.y);
}

}  // namespace

std::uint32_t RayBundles::bundle_for(std::uint64_t key) {
  // Fibonacci hashing with linear probing.
  const std::size_t mask = slots_.size() - 1;
  std::size_t i = static_cast<std::size_t>((key * 0x9E3779B97F4A7C15ull) >> 32) & mask;
  while (slots_[i].stamp == stamp_ && slots_[i].key != key) i = (i + 1) & mask;
  if (slots_[i].stamp == stamp_) return slots_[i].bundle;
  const auto bundle = static_cast<std::uint32_t>(keys_.size());
  slots_[i] = {key, bundle, stamp_};
  keys_.push_back(key);
  if (2 * keys_.size() > slots_.size()) grow();
  return bundle;
}

void RayBundles::grow() {
  slots_.assign(2 * slots_.size(), Slot{});
  stamp_ = 1;
  const std::size_t mask = slots_.size() - 1;
  for (std::uint32_t b = 0; b < keys_.size(); ++b) {
    std::size_t i = static_cast<std::size_t>((keys_[b] * 0x9E3779B97F4A7C15ull) >> 32) & mask;
    while (slots_[i].stamp == stamp_) i = (i + 1) & mask;
    slots_[i] = {keys_[b], b, stamp_};
  }
}

void RayBundles::group(std::span<const Vec2> unit_directions) {
  keys_.clear();
  bundle_of_.resize(unit_directions.size());
  if (++stamp_ == 0) {  // wrapped: slots of long ago would read as filled
    std::fill(slots_.begin(), slots_.end(), Slot{});
    stamp_ = 1;
  }
  for (std::size_t i = 0; i < unit_directions.size(); ++i) bundle_of_[i] = bundle_for(direction_key(unit_directions[i]));
  // Counting sort of the rays by bundle (stable: each bundle's rays stay ascending).
  begin_.assign(keys_.size() + 1, 0);
  for (const std::uint32_t b : bundle_of_) ++begin_[b + 1];
  for (std::size_t b = 1; b < begin_.size(); ++b) begin_[b] += begin_[b - 1];
  order_.resize(bundle_of_.size());
  next_.assign(begin_.begin(), begin_.end() - 1);
  for (std::uint32_t i = 0; i < bundle_of_.size(); ++i) order_[next_[bundle_of_[i]]++] = i;
}

}  // namespace ssr::mapping
