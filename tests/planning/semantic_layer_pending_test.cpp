// SPDX-License-Identifier: Apache-2.0
// A label whose LLM answer is pending: the semantic layer (ssr) and the baselines' RelevanceCache
// use the kb's score until the answer is there, ask again every cycle meanwhile, and switch to the
// LLM's score in the first cycle after it arrived.
#include <gtest/gtest.h>

#include "ssr/planning/baselines/semantic_scoring.hpp"
#include "ssr/planning/ssr/semantic_layer.hpp"
#include "ssr/reasoning/pending_relevance.hpp"
#include "ssr/reasoning/reasoner.hpp"

namespace ssr::planning {
namespace {

constexpr double kKbScore = 0.2;
constexpr double kLlmScore = 0.9;

// relevance_now() says "pending, kb score" until `answered`, then gives the LLM's score.
class PendingReasoner final : public reasoning::Reasoner {
 public:
  bool answered = false;
  std::vector<std::vector<std::string>> asked;  ///< the labels of every relevance_now() call

  Goal parse(std::string_view instruction) override { return Goal{"bed", std::string(instruction)}; }
  std::vector<reasoning::Relevance> relevance(std::string_view, const std::vector<std::string>& labels) override {
    std::vector<reasoning::Relevance> out;
    for (const auto& l : labels) out.push_back({l, kLlmScore, "llm", false});
    return out;
  }
  std::vector<reasoning::Relevance> relevance_now(std::string_view target, const std::vector<std::string>& labels) override {
    asked.push_back(labels);
    if (answered) return relevance(target, labels);
    std::vector<reasoning::Relevance> out;
    for (const auto& l : labels) out.push_back({l, kKbScore, "kb", true});
    return out;
  }
  bool is_meaningless(std::string_view) const override { return false; }
  std::vector<std::string> known_categories() const override { return {"bed"}; }
  std::optional<std::string> canonical_category(std::string_view) const override { return std::nullopt; }
  reasoning::ReasoningStats stats() const override { return {}; }
};

// The batch both of them send: fresh labels first, then the pending ones, in one call; an
// answered label is asked no more.
TEST(PendingRelevance, AsksFreshLabelsAndPendingOnesInOneBatchUntilAnswered) {
  PendingReasoner reasoner;
  reasoning::PendingRelevance pending;
  EXPECT_TRUE(pending.ask(reasoner, "bed", {}).empty());  // nothing to ask: no call
  EXPECT_TRUE(reasoner.asked.empty());
  auto a = pending.ask(reasoner, "bed", {"pillow", "lamp"});
  ASSERT_EQ(a.size(), 2u);
  EXPECT_TRUE(a[0].fresh && a[0].pending);
  EXPECT_EQ(a[0].score, kKbScore);
  EXPECT_EQ(pending.labels(), (std::set<std::string>{"lamp", "pillow"}));
  a = pending.ask(reasoner, "bed", {"sofa"});
  ASSERT_EQ(reasoner.asked.back(), (std::vector<std::string>{"sofa", "lamp", "pillow"}));
  EXPECT_TRUE(a[0].fresh);
  EXPECT_FALSE(a[1].fresh);
  reasoner.answered = true;
  a = pending.ask(reasoner, "bed", {});
  ASSERT_EQ(a.size(), 3u);
  EXPECT_FALSE(a[0].pending);
  EXPECT_EQ(a[0].score, kLlmScore);
  EXPECT_TRUE(pending.labels().empty());
  EXPECT_TRUE(pending.ask(reasoner, "bed", {}).empty());
  EXPECT_EQ(reasoner.asked.size(), 3u);
}

Detection pillow_at(double x) { return Detection{"pillow", 0.1, {x, 1.0, 0.5}, 50}; }

TEST(PendingRelevance, SemanticLayerUsesTheKbScoreUntilTheLlmAnswersThenTheLlmScore) {
  auto reasoner = std::make_shared<PendingReasoner>();
  ssr_planner::SemanticLayer layer(true, mapping::SemanticBufferOptions{}, 0.5, reasoner);
  layer.reset("bed");
  layer.update(0.0, {pillow_at(1.0)});
  ASSERT_EQ(layer.cloud().size(), 1u);
  EXPECT_DOUBLE_EQ(layer.cloud().points()[0].relevance, kKbScore);
  EXPECT_EQ(layer.pending(), std::set<std::string>{"pillow"});

  layer.update(0.5, {});  // still pending: asked again, still the kb's score
  ASSERT_EQ(reasoner->asked.size(), 2u);
  EXPECT_EQ(reasoner->asked[1], std::vector<std::string>{"pillow"});
  EXPECT_DOUBLE_EQ(*layer.relevance("pillow"), kKbScore);

  reasoner->answered = true;  // the answer is in the reasoner's cache now
  layer.update(1.0, {});
  EXPECT_DOUBLE_EQ(*layer.relevance("pillow"), kLlmScore);
  ASSERT_EQ(layer.cloud().size(), 1u);
  EXPECT_DOUBLE_EQ(layer.cloud().points()[0].relevance, kLlmScore);  // the cloud was rebuilt
  EXPECT_TRUE(layer.pending().empty());
  EXPECT_EQ(layer.stats().provisional, 1);
  EXPECT_EQ(layer.stats().llm_answers_used, 1);
  EXPECT_EQ(layer.stats().reasoning_calls, 1);  // re-asks of pending labels are not new calls

  layer.update(1.5, {pillow_at(1.0)});  // answered labels are never asked again
  EXPECT_EQ(reasoner->asked.size(), 3u);
}

TEST(PendingRelevance, RelevanceCacheOfTheBaselinesSwitchesToTheLlmScoreOnceItArrives) {
  auto reasoner = std::make_shared<PendingReasoner>();
  RelevanceCache cache(reasoner);
  cache.reset("bed");
  cache.prepare({pillow_at(1.0)});
  EXPECT_DOUBLE_EQ(*cache.relevance("pillow"), kKbScore);
  EXPECT_EQ(cache.pending(), std::set<std::string>{"pillow"});
  cache.prepare({});
  EXPECT_EQ(reasoner->asked.size(), 2u);
  reasoner->answered = true;
  cache.prepare({});
  EXPECT_DOUBLE_EQ(*cache.relevance("pillow"), kLlmScore);
  EXPECT_TRUE(cache.pending().empty());
  EXPECT_EQ(cache.reasoning_calls(), 1);
  cache.prepare({pillow_at(2.0)});
  EXPECT_EQ(reasoner->asked.size(), 3u);
}

}  // namespace
}  // namespace ssr::planning
