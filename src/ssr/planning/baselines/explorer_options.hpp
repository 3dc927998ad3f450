// SPDX-License-Identifier: Apache-2.0
#pragma once
// Options every baseline explorer shares: the planner's map, the stop decision of every planner
// (stop_decision.hpp: goal rule, evidence, verification, watchdog), the path horizon and the
// blacklist radius.
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "ssr/core/geometry.hpp"
#include "ssr/mapping/occupancy_options.hpp"
#include "ssr/planning/stop_decision.hpp"

namespace ssr::planning {

struct ExplorerOptions {
  StopOptions stop;
  mapping::OccupancyOptions occupancy;
  double search_distance =
      60.0;  ///< metres of path searched per cycle (DistanceField bound; as `ssr`)
  std::size_t min_frontier_size = 3;  ///< cells
  double blacklist_radius = 0.6;  ///< metres around an abandoned target
  bool is_valid(std::string* error) const;
};

/// Whether an explorer reads the frontier keys. kNotRead (`random`, which has neither
/// frontiers nor a blacklist): min_frontier_size and blacklist_radius are not read, so setting them
/// is an unknown key, not a silent no-op.
enum class FrontierKeys { kRead, kNotRead };

/// Reads the keys above (flat, plus section `occupancy`) without finish(); throws ssr::Error.
ExplorerOptions read_explorer_keys(ConfigReader& reader, FrontierKeys frontier_keys = FrontierKeys::kRead);
/// read_explorer_keys() and finish().
ExplorerOptions read_explorer_options(const YAML::Node& config, const std::string& source,
                                      FrontierKeys frontier_keys = FrontierKeys::kRead);

}  // namespace ssr::planning
