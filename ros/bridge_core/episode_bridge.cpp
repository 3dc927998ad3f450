// SPDX-License-Identifier: Apache-2.0
#include "episode_bridge.hpp"

#include <chrono>
#include <cmath>

#include "ssr/core/error.hpp"
#include "ssr/core/file_io.hpp"
#include "ssr/eval/episode_output.hpp"
#include "ssr/eval/episode_simulator.hpp"
#include "ssr/eval/preset.hpp"
#include "ssr/eval/random_streams.hpp"
#include "ssr/planning/goal_rule.hpp"
#include "ssr/reasoning/reasoner.hpp"
#include "ssr/sim/scene.hpp"

namespace ssr::rosio {
namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

// Lockstep: the node's answer to the step at `stamp`. An answer without an episode asks for the
// step again soon; silence for a second means the step was lost to a connection still being made.
PlannerAnswer await_answer(RobotLink& link, const Observation& obs, const Stamp& stamp, double timeout_s) {
  const auto begin = Clock::now();
  auto published = begin;
  for (;;) {
    bool without_episode = false;
    if (auto answer = link.poll_answer(stamp, without_episode)) return *answer;
    if (seconds_since(begin) > timeout_s) throw Error(link.no_answer(stamp, timeout_s));
    if (seconds_since(published) > (without_episode ? 0.05 : 1.0)) {
      link.resend(obs, stamp, !without_episode);
      published = Clock::now();
    }
  }
}

}  // namespace

Stamp step_stamp(int cycle, double period_s) {
  const auto ns = static_cast<std::int64_t>(std::llround(cycle * period_s * 1e9)) + 1'000'000'000;
  return {ns / 1'000'000'000, static_cast<std::uint32_t>(ns % 1'000'000'000)};
}

eval::EpisodeRun run_bridge(const BridgeOptions& options, const LinkFactory& make_link) {
  const auto wall_start = Clock::now();
  const auto run_options = eval::run_command_options(options.run, false);
  const eval::SceneTruth truth(sim::load_scene(options.run.scene), eval::truth_options(run_options));
  auto reasoner = reasoning::make_reasoner(options.run.reasoning);
  const eval::Episode episode = eval::make_run_episode(options.run, run_options, truth, *reasoner);
  eval::EpisodeSimulator sim(truth, episode, run_options);
  const auto link = make_link(episode, reasoner->known_categories());
  if (options.lockstep && run_options.lidar.mount_forward != 0) {
    link->warn("lidar.mount_forward is " + std::to_string(run_options.lidar.mount_forward) +
               ": run the planner node with the same lidar offset (lidar_offset [" +
               std::to_string(run_options.lidar.mount_forward) + ", 0, 0])");
  }
  const double period = run_options.step_period_s;
  // What `ssrzson run` gives its planner: the seed and the budget (PolicyContext).
  link->start(episode, eval::policy_seed_for(episode.seed, run_options.policy_seed),
              {run_options.max_steps, run_options.max_steps * period});

  eval::EpisodeRun run;
  planning::CategoryMatcher is_goal(reasoner);
  is_goal.reset(episode.goal_category);
  std::string stop_reason, planner;
  while (!sim.done()) {
    const auto step_start = Clock::now();
    const int cycle = sim.cycle();
    const Observation obs = sim.observe();
    const Stamp stamp = step_stamp(cycle, period);
    link->publish(obs, stamp);
    const PlannerAnswer answer = options.lockstep ? await_answer(*link, obs, stamp, options.cycle_timeout_s)
                                                  : link->follow_way_point(std::max(0.0, period - seconds_since(step_start)));
    stop_reason = answer.command.reason;
    if (!answer.planner.empty()) planner = answer.planner;
    const auto outcome = sim.apply(answer.command, answer.planning_ms);
    run.steps.push_back(eval::make_step_record(cycle, obs, answer.command, is_goal, answer.planning_ms, outcome));
  }

  auto& r = run.result;
  r.planner = planner;
  r.episode_id = episode.id;
  r.scene = episode.scene;
  r.goal_category = episode.goal_category;
  r.instruction = episode.instruction;
  r.parsed_category = episode.goal_category;  // the bridge parsed it with the same reasoner
  r.parse_ok = true;
  r.seed = episode.seed;
  r.geodesic_distance = episode.geodesic_distance;
  r.termination = sim.termination();
  r.stop_reason = stop_reason;
  r.invalid_commands = sim.robot().invalid_commands();
  r.metrics = sim.metrics();
  r.outcome = sim.outcome(r.metrics);
  r.wall_s = seconds_since(wall_start);
  run.positions = sim.positions();
  run.final_pose = sim.pose();
  if (!options.run.out.empty()) {
    write_file_atomic(options.run.out / "trajectory.json", eval::trajectory_to_json(episode, run));
  }
  return run;
}

}  // namespace ssr::rosio
