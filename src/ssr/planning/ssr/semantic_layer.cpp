// SPDX-License-Identifier: Apache-2.0
#include "ssr/planning/ssr/semantic_layer.hpp"

#include "ssr/core/error.hpp"
#include "ssr/reasoning/reasoner.hpp"

namespace ssr::planning::ssr_planner {

SemanticLayer::SemanticLayer(bool enabled, mapping::SemanticBufferOptions buffer_options, double alpha,
                             std::shared_ptr<reasoning::Reasoner> reasoner)
    : enabled_(enabled), alpha_(alpha), reasoner_(std::move(reasoner)), buffer_(buffer_options) {
  if (enabled_ && !reasoner_) throw Error("SemanticLayer: semantics enabled but no reasoner given");
}

void SemanticLayer::reset(const std::string& target) {
  target_ = target;
  buffer_.reset();
  relevance_.clear();
  pending_.clear();
  memory_.clear();
  cloud_ = mapping::SemanticCloud();
  index_ = SemanticIndex();
  instances_ = SemanticIndex();
}

void SemanticLayer::update(double time, const std::vector<Detection>& detections) {
  if (!enabled_) return;
  const mapping::BufferUpdate u = buffer_.update(time, detections);
  // Relevance of labels never seen in this episode and of those still pending, in one batch.
  std::vector<std::string> fresh;
  for (const auto& label : u.new_labels) {
    if (!relevance_.count(label)) fresh.push_back(label);
  }
  stats_.cache_hits += static_cast<std::int64_t>(u.accepted) - static_cast<std::int64_t>(fresh.size());
  bool changed = !fresh.empty();
  if (!fresh.empty()) {
    ++stats_.reasoning_calls;
    stats_.labels_scored += static_cast<std::int64_t>(fresh.size());
  }
  for (const auto& a : pending_.ask(*reasoner_, target_, fresh)) {
    if (a.fresh) {
      if (!a.score) ++stats_.meaningless;
      if (a.pending) ++stats_.provisional;
    } else if (!a.pending) {  // the LLM's answer arrived: it replaces the kb's score from now on
      ++stats_.llm_answers_used;
      if (relevance_[a.label] != a.score) changed = true;
    }
    relevance_[a.label] = a.score;
  }
  for (const auto& cell : u.changed_cells) {
    const auto best = buffer_.best(cell);
    if (!best) continue;
    auto& slot = memory_[CellKey{cell.x, cell.y}];
    if (slot.detection.category.empty() || best->detection.confidence > slot.detection.confidence) {
      slot = *best;
      changed = true;
    }
  }
  if (!changed) return;
  std::vector<mapping::BufferedDetection> all;
  all.reserve(memory_.size());
  for (const auto& [key, d] : memory_) all.push_back(d);
  mapping::SemanticCloudOptions options;
  options.alpha = alpha_;
  cloud_ = mapping::SemanticCloud(all, relevance_, options);
  std::vector<SemanticPoint> pts;
  pts.reserve(cloud_.size());
  for (const auto& p : cloud_.points()) pts.push_back({p.position.xy(), p.strength, p.label, p.confidence});
  index_ = SemanticIndex(std::move(pts));
  if (instance_radius_ > 0) instances_ = SemanticIndex::instances_of(index_, instance_radius_);
}

std::optional<double> SemanticLayer::relevance(const std::string& label) const {
  const auto it = relevance_.find(label);
  return it == relevance_.end() ? std::nullopt : it->second;
}

}  // namespace ssr::planning::ssr_planner
