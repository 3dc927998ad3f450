// SPDX-License-Identifier: Apache-2.0
// SsrPolicy's end of the stop decision's ladder: when neither a local tour nor a target region
// gives it somewhere to go, the nearest reachable frontier (where ssr explores), then the stop
// decision's last resorts (verify a doubtful candidate, look around), the camera sweep, the
// squeeze through a gap the inflation closes, and the stop decision's final command (the
// best-supported candidate, or give up).
#include <cmath>

#include "ssr/planning/ssr/format_point.hpp"
#include "ssr/planning/ssr/ssr_policy.hpp"

namespace ssr::planning::ssr_planner {

Command SsrPolicy::take(Command command) {
  mode_ = stop_.mode().empty() ? "stop" : stop_.mode();
  reason_ = command.reason;
  if (command.stop || command.path.empty() || mode_ == "look" || mode_ == "squeeze") {
    path_ = command.path;  // the ladder's look-around and squeeze are no goals: they must not re-arm the look-around
    path_goal_.reset();
    return command;
  }
  // Followed like any goal, so the replan period and the progress watchdog apply to it.
  const Vec2 goal = command.path.back();
  Command followed = follow(std::move(command.path), goal, command.reason, mode_);
  return followed;
}

Command SsrPolicy::give_up_ladder(const Observation& obs, const Vec2& robot) {
  // The sampled sets can miss a narrow opening: the nearest reachable frontier.
  const auto frontier = field_.valid() ? field_.nearest_reached([&](const CellIndex& c) {
    return grid_->is_frontier(c) && !blocked(grid_->to_world(c)) && distance(grid_->to_world(c), robot) > options_.viewpoint_reached;
  }) : std::nullopt;
  if (frontier) {
    if (auto path = field_.path_to(*grid_, *frontier)) {
      ++stats_.counters["frontier_fallbacks"];
      return follow(std::move(*path), grid_->to_world(*frontier), "fallback: nearest frontier " +
                    fmt_point(grid_->to_world(*frontier)), "explore", GoalKind::kFrontier);
    }
  }
  const bool frontiers_left = !grid_->frontier_cells().empty();  // the grid does not change below
  if (auto c = stop_.last_resort(obs.pose, *grid_, field_, frontiers_left)) return take(*c);
  // Lidar exploration is complete but the target was not found: objects in rooms the lidar mapped
  // from a distance may never have been in the camera's view, so look at those surfaces first.
  if (!sweeping_ && options_.camera_sweep && options_.camera_coverage == "off") {
    sweeping_ = true;
    region_planner_.reset();  // region terms were computed without the surfaces
    ++stats_.counters["camera_sweeps"];
    return plan(obs);
  }
  if (auto c = stop_.squeeze(obs.pose, *grid_, frontiers_left)) return take(*c);
  return take(stop_.final_command(obs.pose, *grid_, field_, "exploration complete: no frontier or active region left"));
}

PlannerStats SsrPolicy::stats() const {
  PlannerStats s = stats_;
  for (const auto& [name, n] : stop_.counters()) s.counters[name] += n;
  return s;
}

}  // namespace ssr::planning::ssr_planner
