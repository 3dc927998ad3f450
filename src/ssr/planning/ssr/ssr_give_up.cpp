// SPDX-License-Identifier: Apache-2.0
// SsrPolicy's last steps when neither a local tour nor a target region gives it somewhere to go:
// verify any unconfirmed sighting, the nearest reachable frontier, a look around, the camera sweep,
// and only then "exploration complete".
#include <cmath>
#include <limits>

#include "ssr/planning/ssr/format_point.hpp"
#include "ssr/planning/ssr/ssr_policy.hpp"

namespace ssr::planning::ssr_planner {

Command SsrPolicy::give_up_ladder(const Observation& obs, const Vec2& robot) {
  // Before giving up: look again at any target sighting that was never confirmed.
  if (auto v = verify_sighting(robot, std::numeric_limits<double>::infinity(), true)) return *v;
  // Fallback: the nearest reachable frontier (the sampled sets can miss a narrow opening).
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
  // Frontiers left but none reachable: a narrow camera has not seen the floor around the robot, so
  // turn in place (a waypoint square to the left, placed anew each cycle) before giving up, as the
  // explorers do (look_around_turns, docs/baselines.md).
  if (look_around_left_ > 0 && !grid_->frontier_cells().empty()) {
    --look_around_left_;
    ++stats_.counters["look_around_turns"];
    const double left = obs.pose.yaw + 0.5 * M_PI;
    mode_ = "look";
    path_ = {robot + Vec2{std::cos(left), std::sin(left)}};
    path_goal_.reset();
    reason_ = "looking around: no reachable exploration target";
    return {path_, false, reason_};
  }
  // Lidar exploration is complete but the target was not found: objects in rooms the lidar mapped
  // from a distance may never have been in the camera's view, so look at those surfaces first.
  if (!sweeping_ && options_.camera_sweep && options_.camera_coverage == "off") {
    sweeping_ = true;
    region_planner_.reset();  // region terms were computed without the surfaces
    ++stats_.counters["camera_sweeps"];
    return plan(obs);
  }
  mode_ = "done";
  path_.clear();
  path_goal_.reset();
  reason_ = "exploration complete: no frontier or active region left";
  return {{}, true, reason_};
}

}  // namespace ssr::planning::ssr_planner
