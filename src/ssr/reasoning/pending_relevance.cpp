// SPDX-License-Identifier: Apache-2.0
#include "ssr/reasoning/pending_relevance.hpp"

namespace ssr::reasoning {

std::vector<PendingRelevance::Answer> PendingRelevance::ask(Reasoner& reasoner, const std::string& target,
                                                            const std::vector<std::string>& fresh) {
  std::vector<std::string> labels = fresh;
  labels.insert(labels.end(), labels_.begin(), labels_.end());
  std::vector<Answer> out;
  if (labels.empty()) return out;
  const auto scored = reasoner.relevance_now(target, labels);
  out.reserve(labels.size());
  for (std::size_t i = 0; i < labels.size(); ++i) {
    Answer a;
    a.label = labels[i];
    a.fresh = i < fresh.size();
    if (i < scored.size()) {
      a.score = scored[i].score;
      a.pending = scored[i].pending;
    }
    if (a.pending) {
      labels_.insert(a.label);
    } else {
      labels_.erase(a.label);
    }
    out.push_back(std::move(a));
  }
  return out;
}

}  // namespace ssr::reasoning
