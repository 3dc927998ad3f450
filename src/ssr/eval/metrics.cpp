// SPDX-License-Identifier: Apache-2.0
#include "ssr/eval/metrics.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <string>

#include "ssr/core/error.hpp"

namespace ssr::eval {

bool MetricOptions::is_valid(std::string* error) const {
  if (!(success_tolerance >= 0) || !std::isfinite(success_tolerance)) {
    if (error) *error = "success_tolerance must be a finite number >= 0, got " + std::to_string(success_tolerance);
    return false;
  }
  return true;
}

double path_length(const std::vector<Vec2>& positions) {
  double total = 0;
  for (std::size_t i = 1; i < positions.size(); ++i) total += distance(positions[i - 1], positions[i]);
  return total;
}

double percentile(std::vector<double> values, double q) {
  if (values.empty()) return 0;
  std::sort(values.begin(), values.end());
  const double rank = std::ceil(std::clamp(q, 0.0, 1.0) * static_cast<double>(values.size()));
  const auto index = static_cast<std::size_t>(std::max(rank, 1.0)) - 1;
  return values[std::min(index, values.size() - 1)];
}

TimingStats timing_stats(std::vector<double> values_ms) {
  TimingStats s;
  if (values_ms.empty()) return s;
  s.mean = std::accumulate(values_ms.begin(), values_ms.end(), 0.0) / static_cast<double>(values_ms.size());
  s.max = *std::max_element(values_ms.begin(), values_ms.end());
  s.p95 = percentile(std::move(values_ms), 0.95);
  return s;
}

double path_efficiency(double shortest, double executed) {
  const double denominator = std::max(executed, shortest);
  return denominator > 0 ? shortest / denominator : 1.0;
}

EpisodeMetrics compute_metrics(const TrajectorySummary& trajectory, const GoalDistanceFn& goal_distance,
                               const MetricOptions& options) {
  if (trajectory.positions.empty()) throw Error("compute_metrics: trajectory has no start position");
  EpisodeMetrics m;
  m.start_distance = goal_distance(trajectory.positions.front());
  if (!std::isfinite(m.start_distance)) {
    throw Error("compute_metrics: the start cannot reach any goal view cell (invalid episode)");
  }
  m.dts = goal_distance(trajectory.positions.back());
  m.path_length = path_length(trajectory.positions);
  m.steps = static_cast<int>(trajectory.positions.size()) - 1;
  m.collisions = trajectory.collisions;
  m.success = trajectory.stopped && m.dts <= options.success_tolerance;
  const double efficiency = path_efficiency(m.start_distance, m.path_length);
  m.spl = m.success ? efficiency : 0.0;
  double progress = 0;
  if (std::isfinite(m.dts)) {
    progress = m.start_distance > 0 ? std::clamp(1.0 - m.dts / m.start_distance, 0.0, 1.0) : 1.0;
  }
  m.soft_spl = progress * efficiency;
  m.planning_ms = timing_stats(trajectory.planning_ms);
  m.llm_wait_ms = timing_stats(trajectory.llm_wait_ms);
  return m;
}

}  // namespace ssr::eval
