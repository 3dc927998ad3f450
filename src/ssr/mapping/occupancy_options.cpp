#include <cmath>
#include <string>

#include "ssr/mapping/occupancy_grid.hpp"

namespace ssr::mapping {

bool OccupancyOptions::is_valid(std::string* error) const {
  auto bad = [&](const std::string& message) {
    if (error) *error = message;
    return false;
  };
  if (!(resolution > 0.0 && resolution <= 1.0)) return bad("resolution must be in (0, 1] m, got " + std::to_string(resolution));
  if (!std::isfinite(floor_z)) return bad("floor_z must be finite");
  if (!(obstacle_min_z >= 0.0 && obstacle_max_z > obstacle_min_z)) {
    return bad("need 0 <= obstacle_min_z < obstacle_max_z, got " + std::to_string(obstacle_min_z) + " and " +
               std::to_string(obstacle_max_z));
  }
  if (!(max_range > 0.0)) return bad("max_range must be > 0, got " + std::to_string(max_range));
  if (!(robot_radius >= 0.0 && robot_radius < 2.0)) return bad("robot_radius must be in [0, 2) m, got " + std::to_string(robot_radius));
  return true;
}

}  // namespace ssr::mapping
