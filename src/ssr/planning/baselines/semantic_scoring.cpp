// SPDX-License-Identifier: Apache-2.0
#include "ssr/planning/baselines/semantic_scoring.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>

#include "ssr/core/error.hpp"
#include "ssr/reasoning/reasoner.hpp"

namespace ssr::planning {

bool SemanticScoreParams::is_valid(std::string* error) const {
  auto fail = [&](const std::string& m) {
    if (error) *error = m;
    return false;
  };
  if (!(radius > 0)) return fail("semantic_radius must be > 0");
  if (!(sigma > 0)) return fail("semantic_sigma must be > 0");
  return true;
}

void read_semantic_score_params(ConfigReader& reader, SemanticScoreParams& params) {
  reader.get("semantic_radius", params.radius);
  reader.get("semantic_sigma", params.sigma);
  reader.get("semantic_distance_weighted", params.distance_weighted);
}

double semantic_score(const mapping::SemanticCloud& cloud, const std::vector<Vec2>& positions,
                      const SemanticScoreParams& params) {
  if (positions.empty() || cloud.empty()) return 0;
  // One radius query around the positions' bounding circle, then exact distances.
  Vec2 centre;
  for (const auto& p : positions) centre += p;
  centre = centre / static_cast<double>(positions.size());
  double extent = 0;
  for (const auto& p : positions) extent = std::max(extent, distance(p, centre));
  double best = 0;
  for (const auto& hit : cloud.within_radius(centre, extent + params.radius + 1e-9)) {
    const auto& point = cloud.points()[hit.index];
    if (point.relevance <= best) continue;  // cannot beat the best even at distance 0
    double d = std::numeric_limits<double>::infinity();
    for (const auto& p : positions) d = std::min(d, distance(point.position.xy(), p));
    if (d > params.radius) continue;
    const double w =
        params.distance_weighted ? std::exp(-d * d / (2 * params.sigma * params.sigma)) : 1.0;
    best = std::max(best, point.relevance * w);
  }
  return best;
}

RelevanceCache::RelevanceCache(std::shared_ptr<reasoning::Reasoner> reasoner)
    : reasoner_(std::move(reasoner)) {
  if (!reasoner_) throw Error("RelevanceCache: no reasoner given");
}

void RelevanceCache::reset(const std::string& target) {
  target_ = target;
  scores_.clear();
  pending_.clear();
}

void RelevanceCache::prepare(const std::vector<Detection>& detections) {
  std::set<std::string> fresh;
  for (const auto& d : detections) {
    if (!d.category.empty() && !scores_.count(d.category)) fresh.insert(d.category);
  }
  if (!fresh.empty()) {
    ++calls_;
    labels_ += static_cast<std::int64_t>(fresh.size());
  }
  for (const auto& a : pending_.ask(*reasoner_, target_, {fresh.begin(), fresh.end()})) scores_[a.label] = a.score;
}

std::optional<double> RelevanceCache::relevance(const std::string& label) const {
  const auto it = scores_.find(label);
  return it == scores_.end() ? std::nullopt : it->second;
}

}  // namespace ssr::planning
