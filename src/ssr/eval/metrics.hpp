// SPDX-License-Identifier: Apache-2.0
#pragma once
// Episode metrics in the Habitat ObjectNav conventions, as pure functions over a recorded
// trajectory and a ground-truth distance-to-goal function (docs/evaluation.md §Metrics).
//
//   success  = stopped && d(end) <= success_tolerance   (d = geodesic distance to the nearest
//              goal view cell; view cells are navigable cells within success_distance of a goal box)
//   SPL      = success * l / max(p, l)                   (l = d(start), p = executed path length)
//   SoftSPL  = clamp(1 - d(end) / d(start), 0, 1) * l / max(p, l)
//   DTS      = d(end)                                    (Habitat DistanceToGoal: to the nearest view point)
#include <functional>
#include <string>
#include <vector>

#include "ssr/core/geometry.hpp"

namespace ssr::eval {

/// Geodesic distance (metres) from a position to the nearest goal view cell; +inf if unreachable.
using GoalDistanceFn = std::function<double(const Vec2&)>;

struct MetricOptions {
  /// A stop counts as a success when d(end) is at most this (metres); 0.1 m absorbs the
  /// discretisation of the 0.05 m navigation grid.
  double success_tolerance = 0.1;
  bool is_valid(std::string* error) const;
};

/// What the metrics need from one episode.
struct TrajectorySummary {
  std::vector<Vec2> positions;     ///< start position, then the position after every step
  bool stopped = false;            ///< the policy issued `stop` (running out of steps is not stopping)
  int collisions = 0;
  std::vector<double> planning_ms; ///< wall time of each Policy::step call
  std::vector<double> llm_wait_ms; ///< of that, time spent waiting on an LLM (empty = none recorded)
};

struct TimingStats {
  double mean = 0;
  double p95 = 0;  ///< nearest-rank 95th percentile
  double max = 0;
};

struct EpisodeMetrics {
  bool success = false;
  double spl = 0;
  double soft_spl = 0;
  double dts = 0;              ///< distance to goal at the end (+inf if the end is unreachable)
  double start_distance = 0;   ///< l = d(start)
  double path_length = 0;      ///< p
  int steps = 0;
  int collisions = 0;
  TimingStats planning_ms;
  TimingStats llm_wait_ms;     ///< per cycle, part of planning_ms (0 with kb or async LLM requests)
};

/// Sum of the lengths of consecutive segments.
double path_length(const std::vector<Vec2>& positions);
/// Mean, nearest-rank p95 and max; all zero for an empty input.
TimingStats timing_stats(std::vector<double> values_ms);
/// Nearest-rank percentile (q in [0, 1]) of `values` (copied and sorted); 0 for an empty input.
double percentile(std::vector<double> values, double q);
/// l / max(p, l), with 1 when both are zero (start already at the goal).
double path_efficiency(double shortest, double executed);
/// Computes every metric. `positions` must hold at least the start. Throws ssr::Error on an
/// empty trajectory or an unreachable start (such an episode must not exist).
EpisodeMetrics compute_metrics(const TrajectorySummary& trajectory, const GoalDistanceFn& goal_distance,
                               const MetricOptions& options = {});

}  // namespace ssr::eval
