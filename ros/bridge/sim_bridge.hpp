// SPDX-License-Identifier: Apache-2.0
#pragma once
// ssrzson_sim_ros: one simulated episode served as a ROS 1 robot on the topics ssrzson_ros reads,
// driven by what it publishes (docs/ros.md); the loop is the shared one of episode_bridge.hpp.
#include "episode_bridge.hpp"

namespace ssr::rosio {

/// run_bridge() over roscpp. Throws ssr::Error on bad input or when no planner answers in time.
eval::EpisodeRun run_ros1_bridge(const BridgeOptions& options);

}  // namespace ssr::rosio
