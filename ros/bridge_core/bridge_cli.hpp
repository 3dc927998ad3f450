// SPDX-License-Identifier: Apache-2.0
#pragma once
// The command line of both simulator bridges (ssrzson_sim_ros, ssrzson_sim_ros2): the same flags,
// the same outcome block on stdout, the same exit codes (0 done, 2 bad input or no planner).
#include <functional>
#include <string>

#include "episode_bridge.hpp"

namespace ssr::rosio {

/// Parses argv (what is left after a ROS init), runs `run` and prints its outcome. `program`
/// names the bridge, `node` the planner node it serves, `lockstep_hint` how that node is put in
/// lockstep. ROS 1 only: `with_record` adds --record.
int bridge_main(int argc, char** argv, const std::string& program, const std::string& node,
                const std::string& lockstep_hint, bool with_record,
                const std::function<eval::EpisodeRun(const BridgeOptions&)>& run);

}  // namespace ssr::rosio
