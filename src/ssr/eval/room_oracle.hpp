// SPDX-License-Identifier: Apache-2.0
#pragma once
// `room_oracle`: a bound, not a planner. It is `ssr` with the room look-ahead on regions and
// viewpoints (room_lookahead, viewpoint_lookahead; docs/planner.md §12) whose room beliefs are the
// scene's true room types instead of those inferred from the objects seen. It measures what the
// look-ahead could gain if room inference were perfect. Like `oracle` it lives in eval because it
// reads ground truth; reports label it a bound. `room_oracle_seen` separates what recognising
// the rooms already observed is worth from knowing those not yet seen; `room_oracle_seen_next_door`
// adds to it the room beliefs' prior for the rooms next to them (the layout prior).
#include <functional>
#include <memory>
#include <string>

#include <yaml-cpp/yaml.h>

#include "ssr/eval/bounds.hpp"  // kRoomOracle, kRoomOracleSeen
#include "ssr/eval/scene_truth.hpp"
#include "ssr/mapping/occupancy_grid.hpp"
#include "ssr/planning/policy.hpp"
#include "ssr/planning/ssr/room_beliefs.hpp"

namespace ssr::eval {

bool is_room_oracle(const std::string& name);
/// The planner a bound is built on ("ssr" for the room oracles); any other name as it is.
std::string planner_behind(const std::string& name);
/// `ssr`'s config with both look-ahead switches on (variant assignments apply after it).
YAML::Node room_oracle_config(YAML::Node ssr_config);
/// The scene's room type at a point ("" outside every room); with `seen`, only where the map it
/// returns has seen the point's cell (free or occupied), "" elsewhere.
planning::ssr_planner::RoomTruth scene_room_truth(const sim::Scene& scene,
                                                   std::function<const mapping::OccupancyGrid&()> seen = {});
/// `name` is kRoomOracle, kRoomOracleSeen or kRoomOracleSeenNextDoor. Throws ssr::Error when
/// `context` makes an invalid ssr.
std::unique_ptr<planning::Policy> make_room_oracle(const std::string& name, const SceneTruth& truth,
                                                   const planning::PolicyContext& context);

}  // namespace ssr::eval
