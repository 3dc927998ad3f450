// SPDX-License-Identifier: Apache-2.0
#pragma once
// Which map cells the camera has looked at: the "covered" layer behind S_cov. The detector only
// reports what the camera sees, so a cell the lidar mapped but the camera never faced is still
// unobserved for object search (TARE likewise separates the mapping lidar from a shorter-range
// coverage sensor). Each update casts rays across the camera's planar FOV (sensor range, angle α,
// around the pose's yaw) over the occupancy grid; free cells along a ray and the first occupied
// cell it meets are covered; a ray stops at that occupied cell or at the first unknown cell.
// Storage is a dense byte grid over the occupancy grid's index range, grown in chunks.
#include <cstdint>
#include <vector>

#include "ssr/core/geometry.hpp"
#include "ssr/mapping/occupancy_grid.hpp"

namespace ssr::planning::ssr_planner {

class CameraCoverage {
 public:
  /// Throws ssr::Error unless range > 0, 0 < fov <= 2π and rays >= 1.
  CameraCoverage(double range, double fov, int rays);
  void reset();
  /// Marks what the camera at `pose` sees now; returns the number of newly covered cells.
  int update(const mapping::OccupancyGrid& grid, const Pose2& pose);
  bool covered(const CellIndex& c) const {
    if (c.x < min_.x || c.y < min_.y || c.x > max_.x || c.y > max_.y) return false;
    return cells_[offset(c)] != 0;
  }
  std::size_t covered_count() const { return count_; }
  /// The covered flags as a dense row-major array (1 = covered) over [min_index, max_index], for
  /// hot loops that check their bounds once; empty before the first update.
  const std::uint8_t* data() const { return cells_.data(); }
  CellIndex min_index() const { return min_; }
  CellIndex max_index() const { return max_; }
  int width() const { return max_.x - min_.x + 1; }

 private:
  std::size_t offset(const CellIndex& c) const {
    return static_cast<std::size_t>(c.y - min_.y) * static_cast<std::size_t>(max_.x - min_.x + 1) +
           static_cast<std::size_t>(c.x - min_.x);
  }
  void ensure(const CellIndex& lo, const CellIndex& hi);

  double range_;
  double fov_;
  int rays_;
  CellIndex min_{0, 0};
  CellIndex max_{-1, -1};
  std::vector<std::uint8_t> cells_;
  std::size_t count_ = 0;
};

}  // namespace ssr::planning::ssr_planner
