// SPDX-License-Identifier: Apache-2.0
#include "ssr/planning/baselines/explorer_options.hpp"

#include "ssr/core/config.hpp"
#include "ssr/core/error.hpp"

namespace ssr::planning {

bool ExplorerOptions::is_valid(std::string* error) const {
  if (!stop.is_valid(error) || !occupancy.is_valid(error)) return false;
  auto fail = [&](const std::string& m) {
    if (error) *error = m;
    return false;
  };
  if (!(search_distance > 0)) return fail("search_distance must be > 0");
  if (min_frontier_size < 1) return fail("min_frontier_size must be >= 1");
  if (!(blacklist_radius > 0)) return fail("blacklist_radius must be > 0");
  return true;
}

ExplorerOptions read_explorer_keys(ConfigReader& reader, FrontierKeys frontier_keys) {
  ExplorerOptions o;
  o.stop = read_stop_options(reader);
  o.occupancy = mapping::read_occupancy_options(reader.section("occupancy"));
  reader.get("search_distance", o.search_distance);
  if (frontier_keys == FrontierKeys::kRead) {
    reader.get("min_frontier_size", o.min_frontier_size);
    reader.get("blacklist_radius", o.blacklist_radius);
  }
  std::string error;
  if (!o.is_valid(&error)) throw Error(reader.source() + ": " + error);
  return o;
}

ExplorerOptions read_explorer_options(const YAML::Node& config, const std::string& source, FrontierKeys frontier_keys) {
  ConfigReader reader(config, source);
  auto o = read_explorer_keys(reader, frontier_keys);
  reader.finish();
  return o;
}

}  // namespace ssr::planning
