// SPDX-License-Identifier: Apache-2.0
// The three further ideas of issue 11 (docs/planner.md §11), each against values computed by hand.
// All three are off by default; the episode-level behaviour of the close look is in ssr_policy_test.
#include <gtest/gtest.h>

#include "ssr/planning/goal_rule.hpp"
#include "ssr/planning/ssr/regions.hpp"
#include "ssr/planning/ssr/semantic_index.hpp"
#include "ssr/planning/ssr/viewpoints.hpp"

namespace ssr::planning::ssr_planner {
namespace {

// --- 1. semantic gain ---------------------------------------------------------------------------

TEST(SsrFurtherIdeas, SemanticGainScalesWhatAViewpointReveals) {
  ViewpointParams p;
  p.rays = 4;
  p.lambda1 = 1.0;
  p.lambda2 = 0.2;
  p.semantic_saturation = 8.0;
  p.semantic_gain = true;
  const ViewpointEvaluator gain(p, 0.1);
  p.semantic_gain = false;
  const ViewpointEvaluator sum(p, 0.1);
  const int full = gain.max_coverage();
  // Full view, 4 of 8 effective points: gain 1·(1 + 0.2·0.5) = 1.1, the same as the sum 1 + 0.1.
  EXPECT_DOUBLE_EQ(gain.score(full, 4), 1.1);
  EXPECT_DOUBLE_EQ(sum.score(full, 4), 1.1);
  // Part of the view, c = q / full: gain c·1.1, sum c + 0.1; equal only at c = 1.
  const int q = full / 3;
  const double c = static_cast<double>(q) / full;
  EXPECT_NEAR(gain.score(q, 4), c * 1.1, 1e-12);
  EXPECT_NEAR(sum.score(q, 4), c + 0.1, 1e-12);
  EXPECT_LT(gain.score(q, 4), sum.score(q, 4));
  // Nothing new to see beside 8 related points: gain 0; the sum still gives 0.2.
  EXPECT_DOUBLE_EQ(gain.score(0, 8), 0.0);
  EXPECT_DOUBLE_EQ(sum.score(0, 8), 0.2);
}

// --- 2. context check: the close-look rule of the goal tracker ----------------------------------

Detection toilet_at(double x) { return {"toilet", 0.9, {x, 0, 0.4}, 400}; }

TEST(SsrFurtherIdeas, ASightingThatNeedsACloseLookIsTrustedOnlyAfterKCloseCycles) {
  GoalTracker t({1.0, 0.25, 0.5, 2, 1.0, 40});  // close_look_distance 2 m (the default)
  t.reset("toilet");
  // Two sightings from 5 m: trusted by the plain rule.
  t.observe({toilet_at(5)}, 0, Vec2{0, 0});
  t.observe({toilet_at(5)}, 1, Vec2{0, 0});
  ASSERT_EQ(t.clusters().size(), 1u);
  EXPECT_TRUE(t.confirmed({0, 0}).has_value());
  EXPECT_EQ(t.clusters()[0].close_cycles, 0);
  // Marked out of place: a candidate (worth a look), not a confirmed target.
  t.cluster(0).needs_close_look = true;
  EXPECT_FALSE(t.confirmed({0, 0}).has_value());
  EXPECT_EQ(t.candidate(), std::optional<std::size_t>(0));
  // One sighting from 1.5 m: one close cycle of the two needed.
  t.observe({toilet_at(5)}, 2, Vec2{3.5, 0});
  EXPECT_EQ(t.clusters()[0].close_cycles, 1);
  EXPECT_FALSE(t.confirmed({0, 0}).has_value());
  // Two sightings in one cycle count once; 2.0 m exactly is still close.
  t.observe({toilet_at(5), toilet_at(5.2)}, 3, Vec2{3.0, 0});
  EXPECT_EQ(t.clusters()[0].close_cycles, 2);
  EXPECT_TRUE(t.confirmed({0, 0}).has_value());
}

TEST(SsrFurtherIdeas, WithoutTheRobotsPositionNoSightingIsClose) {
  GoalTracker t({1.0, 0.25, 0.5, 2, 1.0, 40});
  t.reset("toilet");
  t.observe({toilet_at(0)}, 0);
  EXPECT_EQ(t.clusters()[0].close_cycles, 0);
  EXPECT_FALSE(t.clusters()[0].needs_close_look);  // close_look off: only context_check marks one
}

TEST(SsrFurtherIdeas, TheCloseLookKeyMarksEverySightingAndItsDistanceIsTheGoalRules) {
  GoalRuleOptions o{1.0, 0.25, 0.5, 2, 1.0, 40};
  o.close_look = true;
  o.close_look_distance = 1.0;
  GoalTracker t(o);
  t.reset("toilet");
  // Two cycles from 1.5 m (beyond 1 m): seen twice, not trusted.
  t.observe({toilet_at(1.5)}, 0, Vec2{0, 0});
  t.observe({toilet_at(1.5)}, 1, Vec2{0, 0});
  ASSERT_EQ(t.clusters().size(), 1u);
  EXPECT_TRUE(t.clusters()[0].needs_close_look);
  EXPECT_EQ(t.clusters()[0].close_cycles, 0);
  EXPECT_FALSE(t.confirmed({0, 0}).has_value());
  // Two cycles from exactly 1 m: trusted.
  t.observe({toilet_at(1.5)}, 2, Vec2{0.5, 0});
  t.observe({toilet_at(1.5)}, 3, Vec2{0.5, 0});
  EXPECT_TRUE(t.confirmed({0, 0}).has_value());
}

// --- 3. region evidence ---------------------------------------------------------------------------

TEST(SsrFurtherIdeas, RegionEvidenceIsTheNoisyOrOfTheDistinctRelatedLabels) {
  // Floor 0.2, region [0, 4]². Inside: nightstand 0.6 and a weaker nightstand 0.4 (one label, its
  // strongest point counts), wardrobe 0.52, chair 0.15 (below the floor). Outside: lamp 0.9.
  // r_nightstand = (0.6 − 0.2) / 0.8 = 0.5, r_wardrobe = 0.32 / 0.8 = 0.4: 1 − 0.5·0.6 = 0.7.
  const SemanticIndex cloud({{{1, 1}, 0.6, "nightstand"},
                             {{2, 2}, 0.4, "nightstand"},
                             {{3, 3}, 0.52, "wardrobe"},
                             {{1, 3}, 0.15, "chair"},
                             {{5, 5}, 0.9, "lamp"}});
  const Box2 region{{0, 0}, {4, 4}};
  EXPECT_NEAR(region_label_evidence(cloud, region, 0.2), 0.7, 1e-12);
  // The target itself (relevance 1) decides: 1 − 0 = 1.
  const SemanticIndex with_target({{{1, 1}, 0.6, "nightstand"}, {{2, 1}, 1.0, "bed"}});
  EXPECT_NEAR(region_label_evidence(with_target, region, 0.2), 1.0, 1e-12);
  // Nothing related: 0.
  EXPECT_EQ(region_label_evidence(SemanticIndex({{{1, 3}, 0.15, "chair"}}), region, 0.2), 0.0);
  EXPECT_EQ(region_label_evidence(SemanticIndex(), region, 0.2), 0.0);
}

}  // namespace
}  // namespace ssr::planning::ssr_planner
