// SPDX-License-Identifier: Apache-2.0
#pragma once
// The rays of one scan grouped by their direction on the floor plane. A level lidar's channels at
// one azimuth and a level depth camera's pixel column leave the sensor along one 2D line, so the
// occupancy grid's clearing pass walks each line once instead of once per ray (a 160 x 120 depth
// image has 160 lines for 19 200 rays). Two rays share a bundle when the components of their unit
// 2D directions agree to 2^-30: at 20 m their lines are then 2e-8 m apart, so their cells could
// differ only where a ray passes that close to a cell corner. A sensor whose rays all point
// differently (a tilted or non-repetitive lidar) gets one bundle per ray, as before.
#include <cstdint>
#include <span>
#include <vector>

#include "ssr/core/geometry.hpp"
#include "ssr/mapping/key_index.hpp"

namespace ssr::mapping {

class RayBundles {
 public:
  /// Groups ray i by `unit_directions[i]`: a unit 2D vector, or (0, 0) for a ray with no
  /// horizontal extent (all of those share one bundle). Replaces the previous grouping.
  void group(std::span<const Vec2> unit_directions);
  std::size_t size() const { return begin_.empty() ? 0 : begin_.size() - 1; }
  /// The rays of bundle b, ascending; mutable so a caller can put a chosen ray first.
  std::span<std::uint32_t> rays(std::size_t b) {
    return {order_.data() + begin_[b], order_.data() + begin_[b + 1]};
  }

 private:
  KeyIndex bundles_;                       ///< bundle ids by direction key
  std::vector<std::uint32_t> bundle_of_;   ///< per ray
  std::vector<std::uint32_t> begin_;       ///< bundle b's rays are order_[begin_[b], begin_[b + 1])
  std::vector<std::uint32_t> order_;
  std::vector<std::uint32_t> next_;        ///< counting-sort cursors (reused)
};

}  // namespace ssr::mapping
