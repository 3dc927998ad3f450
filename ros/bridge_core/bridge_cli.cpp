// SPDX-License-Identifier: Apache-2.0
#include "bridge_cli.hpp"

#include <cstdio>

#include <CLI/CLI.hpp>

#include "cli_parse.hpp"
#include "reasoning_flags.hpp"
#include "ssr/core/error.hpp"
#include "ssr/eval/episode_output.hpp"

namespace ssr::rosio {

int bridge_main(int argc, char** argv, const std::string& program, const std::string& node,
                const std::string& lockstep_hint, bool with_record,
                const std::function<eval::EpisodeRun(const BridgeOptions&)>& run) {
  BridgeOptions o;
  std::string start;
  int max_steps = 0;
  CLI::App app{program + ": one simulated episode served as a robot to " + node +
                   ". Publishes state_estimation_at_scan, registered_scan, object_detections and "
                   "ssr/instruction from the simulator; follows the node's way_point (or, with --lockstep, its "
                   "ssr/command, one step per planner cycle); ends on ssr/goal_reached or the step budget and "
                   "prints the same outcome as `ssrzson run`.",
               program};
  app.add_option("--scene", o.run.scene, "scene JSON file")->required();
  app.add_option("--instruction", o.run.instruction, "what the person says, e.g. \"Help me find the toilet\"")
      ->required();
  app.add_option("--start", start, "start pose x,y,yaw (m, m, rad); default: drawn from --seed as `ssrzson run` does");
  app.add_option("--seed", o.run.seed, "episode seed (sensor noise, detector, start, planner)")->capture_default_str();
  app.add_option("--max-steps", max_steps, "step budget (default 500)");
  app.add_option("--set", o.run.overrides, "override: section.key=value (robot, lidar, camera, detector, episode)");
  app.add_flag("--lockstep", o.lockstep,
               "one simulator step per planner cycle (" + node + " must run with " + lockstep_hint +
                   "): deterministic, equal to `ssrzson run` with the same scene, seed and planner");
  if (with_record) app.add_option("--record", o.record, "write the published inputs to this rosbag (FILE.bag)");
  app.add_option("--out", o.run.out, "directory for trajectory.json (the format `ssrzson run --out` writes)");
  app.add_option("--world-frame", o.world_frame, "frame of everything published")->capture_default_str();
  app.add_option("--connect-timeout", o.connect_timeout_s, "seconds to wait for " + node)->capture_default_str();
  app.add_option("--cycle-timeout", o.cycle_timeout_s, "lockstep: seconds to wait for one planner cycle")
      ->capture_default_str();
  cli::add_reasoning_flags(app, o.run.reasoning);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  try {
    if (!start.empty()) o.run.start = cli::parse_pose(start);
    if (max_steps > 0) o.run.max_steps = max_steps;
    std::fputs(eval::format_outcome(run(o)).c_str(), stdout);
  } catch (const Error& e) {
    std::fprintf(stderr, "error: %s: %s\n", program.c_str(), e.what());
    return 2;
  }
  return 0;
}

}  // namespace ssr::rosio
