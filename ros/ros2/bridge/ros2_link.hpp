// SPDX-License-Identifier: Apache-2.0
#pragma once
// ssrzson_sim_ros2: the bridges' episode loop (episode_bridge.hpp) over ROS 2 on Fast DDS, on the
// topics ssrzson_ros2 reads by default (docs/ros2.md). The seed goes out on /ssr/seed; the budget
// is a parameter of the node (budget_cycles, budget_seconds), which the bridge cannot set.
#include "episode_bridge.hpp"

namespace ssr::ros2 {

/// rosio::run_bridge() over ROS 2. Throws ssr::Error on bad input or when no planner answers in time.
eval::EpisodeRun run_ros2_bridge(const rosio::BridgeOptions& options);

}  // namespace ssr::ros2
