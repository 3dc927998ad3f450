// SPDX-License-Identifier: Apache-2.0
#include "ssr/mapping/occupancy_options.hpp"

#include <cmath>
#include <string>

#include "ssr/core/error.hpp"

namespace ssr::mapping {

namespace {
/// Inflation discs are precomputed and counted in 16 bits; this bounds their radius in cells.
constexpr double kMaxInflationCells = 100.0;
/// Evidence is stored in a signed byte.
constexpr int kMaxEvidenceMagnitude = 127;
/// Cells grow with 1 / resolution^2 and every ray's cell walk with 1 / resolution: below 2 cm a
/// cycle costs over 25 times the default 10 cm (docs/hardening.md).
constexpr double kMinResolution = 0.02;
}  // namespace

bool OccupancyOptions::is_valid(std::string* error) const {
  auto bad = [&](const std::string& message) {
    if (error) *error = message;
    return false;
  };
  if (!(resolution >= kMinResolution && resolution <= 1.0))
    return bad("resolution must be in [0.02, 1] m, got " + std::to_string(resolution));
  if (!std::isfinite(floor_z)) return bad("floor_z must be finite");
  if (!(obstacle_min_z >= 0.0 && obstacle_max_z > obstacle_min_z &&
        std::isfinite(obstacle_max_z))) {
    return bad("need 0 <= obstacle_min_z < obstacle_max_z, got " + std::to_string(obstacle_min_z) +
               " and " + std::to_string(obstacle_max_z));
  }
  if (!(max_range > 0.0 && std::isfinite(max_range)))
    return bad("max_range must be > 0, got " + std::to_string(max_range));
  if (!(robot_radius >= 0.0 && robot_radius < 2.0))
    return bad("robot_radius must be in [0, 2) m, got " + std::to_string(robot_radius));
  if (!(inflation_margin >= 0.0 && inflation_margin < 1.0)) {
    return bad("inflation_margin must be in [0, 1) m, got " + std::to_string(inflation_margin));
  }
  if (inflation_radius() / resolution > kMaxInflationCells) {
    return bad("robot_radius + inflation_margin must be at most " +
               std::to_string(kMaxInflationCells) + " cells, got " +
               std::to_string(inflation_radius() / resolution));
  }
  if (!(hit_evidence > 0 && hit_evidence <= kMaxEvidenceMagnitude)) {
    return bad("hit_evidence must be in [1, 127], got " + std::to_string(hit_evidence));
  }
  if (!(miss_evidence > 0 && miss_evidence <= kMaxEvidenceMagnitude)) {
    return bad("miss_evidence must be in [1, 127], got " + std::to_string(miss_evidence));
  }
  if (!(max_evidence >= hit_evidence && max_evidence <= kMaxEvidenceMagnitude)) {
    return bad("max_evidence must be in [hit_evidence, 127], got " + std::to_string(max_evidence));
  }
  if (!(min_evidence < 0 && min_evidence > -hit_evidence)) {
    return bad(
        "min_evidence must be in (-hit_evidence, 0) so one hit on free space marks an obstacle, "
        "got " +
        std::to_string(min_evidence));
  }
  if (!(clear_height_tolerance >= 0.0 && std::isfinite(clear_height_tolerance))) {
    return bad("clear_height_tolerance must be >= 0, got " +
               std::to_string(clear_height_tolerance));
  }
  if (!(contradiction_margin >= 0.0 && contradiction_margin <= 1.0)) {
    return bad("contradiction_margin must be in [0, 1] m, got " +
               std::to_string(contradiction_margin));
  }
  if (!(scan_voxel_size >= 0.0 && scan_voxel_size <= 1.0)) {
    return bad("scan_voxel_size must be in [0, 1] m, got " + std::to_string(scan_voxel_size));
  }
  return true;
}

OccupancyOptions read_occupancy_options(ConfigReader reader) {
  OccupancyOptions o;
  reader.get("resolution", o.resolution);
  reader.get("floor_z", o.floor_z);
  reader.get("obstacle_min_z", o.obstacle_min_z);
  reader.get("obstacle_max_z", o.obstacle_max_z);
  reader.get("max_range", o.max_range);
  reader.get("robot_radius", o.robot_radius);
  reader.get("inflation_margin", o.inflation_margin);
  reader.get("hit_evidence", o.hit_evidence);
  reader.get("miss_evidence", o.miss_evidence);
  reader.get("max_evidence", o.max_evidence);
  reader.get("min_evidence", o.min_evidence);
  reader.get("clear_height_tolerance", o.clear_height_tolerance);
  reader.get("contradiction_margin", o.contradiction_margin);
  reader.get("scan_voxel_size", o.scan_voxel_size);
  reader.finish();
  std::string error;
  if (!o.is_valid(&error)) throw Error(reader.source() + ": " + reader.path("") + error);
  return o;
}

}  // namespace ssr::mapping
