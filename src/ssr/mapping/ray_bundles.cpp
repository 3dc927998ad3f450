// SPDX-License-Identifier: Apache-2.0
#include "ssr/mapping/ray_bundles.hpp"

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

void RayBundles::group(std::span<const Vec2> unit_directions) {
  bundles_.clear();
  bundle_of_.resize(unit_directions.size());
  for (std::size_t i = 0; i < unit_directions.size(); ++i) bundle_of_[i] = bundles_.insert(direction_key(unit_directions[i]));
  // Counting sort of the rays by bundle (stable: each bundle's rays stay ascending).
  begin_.assign(bundles_.size() + 1, 0);
  for (const std::uint32_t b : bundle_of_) ++begin_[b + 1];
  for (std::size_t b = 1; b < begin_.size(); ++b) begin_[b] += begin_[b - 1];
  order_.resize(bundle_of_.size());
  next_.assign(begin_.begin(), begin_.end() - 1);
  for (std::uint32_t i = 0; i < bundle_of_.size(); ++i) order_[next_[bundle_of_[i]]++] = i;
}

}  // namespace ssr::mapping
