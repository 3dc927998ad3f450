// SPDX-License-Identifier: Apache-2.0
#pragma once
// `room_oracle`: a bound, not a planner. It is `ssr` with the room look-ahead on regions and
// viewpoints (room_lookahead, viewpoint_lookahead; docs/planner.md §12) whose room beliefs are the
// scene's true room types instead of those inferred from the objects seen. It measures what the
// look-ahead could gain if room inference were perfect. Like `oracle` it lives in eval because it
// reads ground truth; reports label it a bound.
#include <memory>
#include <string>

#include <yaml-cpp/yaml.h>

#include "ssr/eval/scene_truth.hpp"
#include "ssr/planning/policy.hpp"

namespace ssr::eval {

inline constexpr const char* kRoomOracle = "room_oracle";

/// The planner a bound is built on ("ssr" for room_oracle); any other name as it is.
std::string planner_behind(const std::string& name);
/// `ssr`'s config with both look-ahead switches on (variant assignments apply after it).
YAML::Node room_oracle_config(YAML::Node ssr_config);
/// Throws ssr::Error when `context` makes an invalid ssr.
std::unique_ptr<planning::Policy> make_room_oracle(const SceneTruth& truth, const planning::PolicyContext& context);

}  // namespace ssr::eval
