// SPDX-License-Identifier: Apache-2.0
#pragma once
// Small semantic helpers shared by the semantic baselines:
//  - semantic_score(): how strongly the semantic cloud points near a set of positions (a frontier
//    cluster, a skeleton node) relate to the target: max over points of relevance · w(d);
//  - RelevanceCache: label -> relevance for one episode, asking the Reasoner once per new label
//    in one batch per frame (value_map scores each frame's detections directly).
#include <cstdint>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <unordered_map>
#include <vector>

#include "ssr/core/config.hpp"
#include "ssr/core/geometry.hpp"
#include "ssr/core/types.hpp"
#include "ssr/mapping/semantic_cloud.hpp"
#include "ssr/reasoning/pending_relevance.hpp"

namespace ssr::reasoning {
class Reasoner;
}

namespace ssr::planning {

struct SemanticScoreParams {
  double radius = 2.0;            ///< points farther than this from every position are ignored [m]
  bool distance_weighted = true;  ///< w(d) = exp(-d² / (2 σ²)); false: w = 1 within radius
  double sigma = 1.0;             ///< σ of the distance weight [m]
  bool is_valid(std::string* error) const;
};

/// Reads keys semantic_radius, semantic_sigma, semantic_distance_weighted into `params`.
void read_semantic_score_params(ConfigReader& reader, SemanticScoreParams& params);

/// max over cloud points p with d(p) = min_i |p.xy - positions[i]| <= radius of relevance(p)·w(d);
/// 0 with no such point or no positions. Uses the label relevance I_target (not α·confidence):
/// a confidently seen but unrelated object does not attract the explorer.
double semantic_score(const mapping::SemanticCloud& cloud, const std::vector<Vec2>& positions,
                      const SemanticScoreParams& params);

class RelevanceCache {
 public:
  /// Throws ssr::Error on a null reasoner.
  explicit RelevanceCache(std::shared_ptr<reasoning::Reasoner> reasoner);
  void reset(const std::string& target);
  /// Scores the labels of `detections` not seen before in one Reasoner::relevance_now() call,
  /// together with the labels whose LLM answer was still pending (they keep the kb's score until
  /// it arrives).
  void prepare(const std::vector<Detection>& detections);
  /// Relevance of a prepared label; nullopt if meaningless or never prepared.
  std::optional<double> relevance(const std::string& label) const;
  std::int64_t reasoning_calls() const { return calls_; }
  std::int64_t labels_scored() const { return labels_; }
  /// Labels still scored by the kb because their LLM answer has not arrived.
  const std::set<std::string>& pending() const { return pending_.labels(); }

 private:
  std::shared_ptr<reasoning::Reasoner> reasoner_;
  std::string target_;
  std::unordered_map<std::string, std::optional<double>> scores_;
  reasoning::PendingRelevance pending_;
  std::int64_t calls_ = 0;
  std::int64_t labels_ = 0;
};

}  // namespace ssr::planning
