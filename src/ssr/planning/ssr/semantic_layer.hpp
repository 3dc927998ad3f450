// SPDX-License-Identifier: Apache-2.0
#pragma once
// Step (1) of a cycle, semantic half (paper §III-A/B): detections -> spatiotemporal buffer ->
// relevance of each new label (asked once per episode; the Reasoner caches across episodes) ->
// semantic cloud. Adapter over mapping::SemanticBuffer / mapping::SemanticCloud and
// reasoning::Reasoner.
//
// The buffer's sliding window decides which detection represents a cell; the planner's semantic
// map keeps, per buffer cell, the most confident detection ever accepted (the cloud must not forget
// a sink because the robot looked away for ten seconds).
//
// Relevance comes from Reasoner::relevance_now(), which never waits on an LLM in async mode: a
// label whose LLM answer is still in flight gets the knowledge base's score, is remembered as
// pending and asked again every cycle (a cache lookup) until the answer is there; the cloud is
// rebuilt in the cycle the answer changes a score. With the kb backend nothing is ever pending.
#include <cstdint>
#include <map>
#include <memory>
#include <set>
#include <string>
#include <unordered_map>
#include <vector>

#include "ssr/core/types.hpp"
#include "ssr/mapping/semantic_buffer.hpp"
#include "ssr/mapping/semantic_cloud.hpp"
#include "ssr/planning/ssr/semantic_index.hpp"
#include "ssr/reasoning/pending_relevance.hpp"

namespace ssr::reasoning {
class Reasoner;
}

namespace ssr::planning::ssr_planner {

struct SemanticLayerStats {
  std::int64_t reasoning_calls = 0;  ///< Reasoner::relevance() calls (batches of new labels)
  std::int64_t labels_scored = 0;    ///< labels sent to the reasoner
  std::int64_t cache_hits = 0;       ///< detections whose label was already scored this episode
  std::int64_t meaningless = 0;      ///< labels the reasoner marked meaningless
  std::int64_t provisional = 0;      ///< labels first scored by the kb while their LLM answer was pending
  std::int64_t llm_answers_used = 0; ///< pending labels whose LLM answer arrived during the episode
};

class SemanticLayer {
 public:
  /// `reasoner` may be null only when `enabled` is false.
  SemanticLayer(bool enabled, mapping::SemanticBufferOptions buffer_options, double alpha,
                std::shared_ptr<reasoning::Reasoner> reasoner);

  void reset(const std::string& target);
  /// Feeds one cycle's detections; rebuilds the cloud when something changed.
  void update(double time, const std::vector<Detection>& detections);

  /// Also keep the cloud's object instances (SemanticIndex::instances_of, `radius`); 0 = don't.
  void track_instances(double radius) { instance_radius_ = radius; }
  const SemanticIndex& index() const { return index_; }
  /// The instances of index() when tracked (density_over_instances), else empty.
  const SemanticIndex& instances() const { return instances_; }
  const mapping::SemanticCloud& cloud() const { return cloud_; }
  const SemanticLayerStats& stats() const { return stats_; }
  /// Labels still scored by the kb because their LLM answer has not arrived.
  const std::set<std::string>& pending() const { return pending_.labels(); }
  /// The relevance this episode uses for `label` (nullopt: meaningless or never seen).
  std::optional<double> relevance(const std::string& label) const;
  bool enabled() const { return enabled_; }

 private:
  struct CellKey {
    int x, y;
    bool operator<(const CellKey& o) const { return x != o.x ? x < o.x : y < o.y; }
  };

  bool enabled_;
  double alpha_;
  std::shared_ptr<reasoning::Reasoner> reasoner_;
  mapping::SemanticBuffer buffer_;
  std::string target_;
  mapping::RelevanceMap relevance_;
  reasoning::PendingRelevance pending_;
  std::map<CellKey, mapping::BufferedDetection> memory_;  ///< ordered: deterministic cloud order
  mapping::SemanticCloud cloud_;
  SemanticIndex index_;
  double instance_radius_ = 0;
  SemanticIndex instances_;
  SemanticLayerStats stats_;
};

}  // namespace ssr::planning::ssr_planner
