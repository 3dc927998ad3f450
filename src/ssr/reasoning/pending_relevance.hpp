// SPDX-License-Identifier: Apache-2.0
#pragma once
// The labels a planner must ask about again: in async mode Reasoner::relevance_now() answers a
// label whose LLM answer is in flight with the knowledge base's score, marked pending. Each cycle
// the labels seen for the first time and the pending ones go out in one batch (cache lookups for
// the latter) until every answer has arrived. With the kb backend nothing is ever pending.
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "ssr/reasoning/reasoner.hpp"

namespace ssr::reasoning {

class PendingRelevance {
 public:
  struct Answer {
    std::string label;
    std::optional<double> score;  ///< nullopt: meaningless (or no answer)
    bool fresh = false;           ///< one of the labels seen for the first time
    bool pending = false;         ///< still the kb's stand-in; asked again next time
  };
  /// Asks relevance_now(target, fresh + pending) unless both are empty; returns one answer per
  /// label asked, `fresh` first in its order, then the pending labels in sorted order.
  std::vector<Answer> ask(Reasoner& reasoner, const std::string& target, const std::vector<std::string>& fresh);
  void clear() { labels_.clear(); }
  /// Labels still scored by the kb because their LLM answer has not arrived.
  const std::set<std::string>& labels() const { return labels_; }

 private:
  std::set<std::string> labels_;  ///< ordered: the re-ask order is deterministic
};

}  // namespace ssr::reasoning
