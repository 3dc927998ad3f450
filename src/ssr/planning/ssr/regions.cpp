// SPDX-License-Identifier: Apache-2.0
#include "ssr/planning/ssr/regions.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <string>

namespace ssr::planning::ssr_planner {

double gaussian_weight(double squared_distance, double r_xy) {
  const double sigma2 = r_xy * r_xy / 2.0;
  return std::exp(-squared_distance / sigma2);
}

double viewpoint_semantic_score(const SemanticIndex& cloud, const Vec2& v, double r_xy) {
  double weighted = 0, weights = 0;
  cloud.for_each_within(v, r_xy, [&](std::size_t, const SemanticPoint& p, double d2) {
    const double w = gaussian_weight(d2, r_xy);
    weighted += w * p.relevance;
    weights += w;
  });
  return weights > 0 ? weighted / weights : 0.0;
}

std::optional<double> phase_one_search(const SemanticIndex& cloud, const Vec2& center, double radius,
                                       double threshold) {
  const double r2 = radius * radius;
  for (const auto& p : cloud.points()) {  // descending strength
    if ((p.position - center).squared_norm() > r2) continue;
    if (p.relevance > threshold) return p.relevance;
    return std::nullopt;
  }
  return std::nullopt;
}

RegionSemantic region_semantic_score(const SemanticIndex& cloud, const mapping::SubregionGrid& grid,
                                     const mapping::RegionIndex& region, const std::vector<Vec2>& viewpoints,
                                     double r_xy, double phase_one_threshold, bool use_phase_one) {
  const Vec2 c = grid.center(region);
  if (use_phase_one) {
    if (const auto strong = phase_one_search(cloud, c, grid.circumradius(), phase_one_threshold)) {
      return {*strong, 1};
    }
  }
  if (viewpoints.empty()) return {viewpoint_semantic_score(cloud, c, r_xy), 2};
  double sum = 0;
  for (const auto& v : viewpoints) sum += viewpoint_semantic_score(cloud, v, r_xy);
  return {sum / static_cast<double>(viewpoints.size()), 2};
}

double region_label_evidence(const SemanticIndex& cloud, const Box2& bounds, double floor) {
  if (!(floor < 1.0)) return 0.0;
  std::map<std::string, double> strongest;
  cloud.for_each_within(bounds.center(), bounds.extent().norm() / 2, [&](std::size_t, const SemanticPoint& p, double) {
    if (!bounds.contains(p.position) || !(p.relevance > floor)) return;
    double& r = strongest[p.label];
    r = std::max(r, p.relevance);
  });
  double none = 1.0;  // probability that no label is evidence of the target
  for (const auto& [label, r] : strongest) none *= 1.0 - (r - floor) / (1.0 - floor);
  return 1.0 - none;
}

double region_viewpoint_term(const std::vector<double>& screened_scores, int samples_drawn) {
  if (samples_drawn <= 0) return 0.0;
  double sum = 0;
  for (double s : screened_scores) sum += s;
  return sum / samples_drawn;
}

double region_score_as_written(const std::vector<double>& screened_scores, const std::vector<double>& semantic_scores,
                               double semantic_weight) {
  double sum = 0;
  for (std::size_t j = 0; j < screened_scores.size(); ++j) {
    sum += screened_scores[j] + (j < semantic_scores.size() ? semantic_weight * semantic_scores[j] : 0.0);
  }
  return sum;
}

bool persistent_activation(int& streak, double value, double threshold, int cycles) {
  streak = value >= threshold ? streak + 1 : 0;
  return streak >= cycles;
}

std::optional<Vec2> semantic_anchor(const SemanticIndex& cloud, const std::vector<Vec2>& samples, double r_xy) {
  std::optional<Vec2> best;
  double best_score = 0;
  for (const auto& v : samples) {
    const double s = viewpoint_semantic_score(cloud, v, r_xy);
    if (s > best_score) best = v, best_score = s;
  }
  return best;
}

double discounted_score(double score, double path_distance, double distance_scale) {
  if (!(distance_scale > 0)) return score;
  return score * distance_scale / (distance_scale + std::max(0.0, path_distance));
}

std::vector<RegionCandidate> to_explore_list(std::vector<RegionCandidate> candidates, double activation_threshold,
                                             const mapping::SubregionGrid& grid) {
  std::vector<RegionCandidate> out;
  for (auto& c : candidates) {
    const auto state = grid.state(c.index);
    c.state = state;
    if (state == mapping::RegionState::kWorthless) continue;
    if (!c.semantic_active) {
      if (!(c.score > activation_threshold)) continue;
      if (c.viewpoint_term <= 0.0) continue;  // nothing left to see there
    }
    out.push_back(c);
  }
  std::sort(out.begin(), out.end(), [](const RegionCandidate& a, const RegionCandidate& b) {
    if (a.score != b.score) return a.score > b.score;
    if (a.distance != b.distance) return a.distance < b.distance;
    return a.index.x != b.index.x ? a.index.x < b.index.x : a.index.y < b.index.y;
  });
  return out;
}

}  // namespace ssr::planning::ssr_planner
