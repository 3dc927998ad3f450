// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <optional>
#include <vector>

#include "ssr/core/geometry.hpp"
#include "ssr/mapping/distance_field.hpp"
#include "ssr/mapping/occupancy_grid.hpp"

namespace ssr::planning {

/// The give-up ladder's squeeze: frontiers are left, none is reachable, the robot has looked
/// around and swept with the camera. The inflation margin (a hit can lie anywhere in its cell)
/// closes gaps the robot fits through: a gap of about 0.5 m between a bed and a bin, 0.1 m cells,
/// radius 0.18 + 0.05 leaves no passable cell, so a house's only doorway out of the start room can
/// vanish from the map. The squeeze searches once more with the robot's bare radius and goes to
/// the nearest frontier it reaches. A squeeze target the robot came within kReached of is not
/// chosen again (a frontier that stays one once reached, such as unknown space under furniture).
class GapSqueeze {
 public:
  struct Plan {
    std::vector<Vec2> path;
    Vec2 target;
  };
  void reset() {
    reached_.clear();
    current_.reset();
  }
  std::optional<Plan> next(const Vec2& robot, const mapping::OccupancyGrid& grid);

  static constexpr double kReached = 0.5;       ///< m
  static constexpr double kSearchDistance = 30;  ///< m of path

 private:
  std::vector<Vec2> reached_;
  std::optional<Vec2> current_;
  mapping::DistanceField field_;
};

}  // namespace ssr::planning
