// SPDX-License-Identifier: Apache-2.0
#pragma once
// The simulator bridges' episode loop (ssrzson_sim_ros, ssrzson_sim_ros2; docs/ros.md,
// docs/ros2.md): one simulated episode (eval::EpisodeSimulator) served as a robot to a planner
// node, driven by what the node publishes. Only the transport differs between ROS 1 and ROS 2: a
// RobotLink publishes the robot's senses and brings back the node's answers.
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "node_inputs.hpp"
#include "ssr/core/types.hpp"
#include "ssr/eval/commands.hpp"
#include "ssr/eval/runner.hpp"
#include "ssr/planning/policy.hpp"

namespace ssr::rosio {

struct BridgeOptions {
  eval::RunCommand run;   ///< scene, instruction, start, seed, max_steps, --set, reasoning
  bool lockstep = false;  ///< one step per planner cycle (ssr/command), else real time
  std::string record;     ///< ROS 1 only: write the published inputs to this rosbag
  std::string world_frame = "map";
  double connect_timeout_s = 20;  ///< for the planner node to connect
  double cycle_timeout_s = 60;    ///< lockstep: for one planner cycle
};

/// What the planner node told the robot in one step.
struct PlannerAnswer {
  Command command;
  std::string planner;
  double planning_ms = 0;
};

/// One transport between the simulated robot and a planner node.
class RobotLink {
 public:
  virtual ~RobotLink() = default;
  /// Waits for the node, then gives it the episode: the planner seed `ssrzson run` would use, the
  /// budget it would tell its planner, and the instruction. Throws ssr::Error after the timeout.
  virtual void start(const eval::Episode& episode, std::uint64_t planner_seed,
                     const planning::EpisodeBudget& budget) = 0;
  /// Publishes what the robot senses at `stamp`.
  virtual void publish(const Observation& obs, const Stamp& stamp) = 0;
  /// Lockstep: runs the transport for about half a millisecond and returns the node's answer to
  /// the step published at `stamp` if it has come; `without_episode` says the node answered it
  /// without an episode (it had not seen the instruction yet). Throws ssr::Error when interrupted.
  virtual std::optional<PlannerAnswer> poll_answer(const Stamp& stamp, bool& without_episode) = 0;
  /// Lockstep: forgets what the node said to the step at `stamp` and publishes it again;
  /// `after_silence` when the node said nothing (a sample lost while the connection was made).
  virtual void resend(const Observation& obs, const Stamp& stamp, bool after_silence) = 0;
  /// The error when no answer came within `timeout_s`.
  virtual std::string no_answer(const Stamp& stamp, double timeout_s) const = 0;
  /// Real time: waits `seconds` of wall time, then the newest way point and goal_reached.
  virtual PlannerAnswer follow_way_point(double seconds) = 0;
  virtual void warn(const std::string& text) = 0;
};

/// Makes the link once the episode is known; `class_names` are the categories the reasoner knows.
using LinkFactory = std::function<std::unique_ptr<RobotLink>(const eval::Episode& episode,
                                                             const std::vector<std::string>& class_names)>;

/// The stamp of step `cycle`: simulated time from 1 s (a zero stamp means "unset" in ROS).
Stamp step_stamp(int cycle, double period_s);

/// Runs the episode to its end and returns it as `ssrzson run` reports it (format_outcome), with
/// trajectory.json written to options.run.out if set. Throws ssr::Error on bad input or when no
/// planner answers in time.
eval::EpisodeRun run_bridge(const BridgeOptions& options, const LinkFactory& make_link);

}  // namespace ssr::rosio
