// SPDX-License-Identifier: Apache-2.0
// The one goal rule of every planner: confirmation, candidates, the shared keys and one vocabulary.
#include "ssr/planning/goal_rule.hpp"

#include <gtest/gtest.h>

#include "ssr/core/config.hpp"
#include "ssr/core/error.hpp"
#include "ssr/planning/policy.hpp"
#include "ssr/reasoning/reasoner.hpp"

namespace ssr::planning {
namespace {

Detection det(const std::string& c, double conf, Vec3 p) { return {c, conf, p, 100}; }

TEST(GoalRule, ConfirmsAfterKCyclesOfConfidentSightings) {
  GoalTracker t({1.0, 0.25, 0.5, 2, 1.0, 40});
  t.reset("toilet");
  EXPECT_EQ(t.observe({det("toilet", 0.9, {2, 0, 0.4})}, 0), 1);
  EXPECT_FALSE(t.confirmed({0, 0}).has_value());  // one cycle only
  t.observe({}, 1);
  EXPECT_FALSE(t.confirmed({0, 0}).has_value());
  t.observe({det("toilet", 0.6, {2.3, 0, 0.4})}, 2);
  const auto c = t.confirmed({0, 0});
  ASSERT_TRUE(c.has_value());
  EXPECT_EQ(t.clusters()[*c].cycles, 2);
  // Confidence-weighted mean: (0.9·2 + 0.6·2.3) / 1.5 = 2.12.
  EXPECT_NEAR(t.clusters()[*c].position.x, 2.12, 1e-12);
}

TEST(GoalRule, IgnoresOtherCategoriesAndWeakDetections) {
  GoalTracker t;
  t.reset("toilet");
  EXPECT_EQ(t.observe({det("sink", 0.99, {0, 0, 0}), det("toilet", 0.49, {0, 0, 0})}, 0), 0);
  EXPECT_EQ(t.observe({det("sink", 0.99, {0, 0, 0}), det("toilet", 0.49, {0, 0, 0})}, 1), 0);
  EXPECT_FALSE(t.confirmed({0, 0}).has_value());
  EXPECT_FALSE(t.candidate().has_value());
}

TEST(GoalRule, FarApartSightingsAreDifferentObjectsAndTheNearestConfirmedWins) {
  GoalTracker t;
  t.reset("chair");
  t.observe({det("chair", 0.9, {0, 0, 0}), det("chair", 0.9, {5, 0, 0})}, 0);
  EXPECT_EQ(t.clusters().size(), 2u);
  ASSERT_TRUE(t.candidate().has_value());
  t.observe({det("chair", 0.8, {5.2, 0, 0}), det("chair", 0.9, {0.1, 0, 0})}, 1);
  ASSERT_TRUE(t.confirmed({4, 0}).has_value());
  EXPECT_EQ(*t.confirmed({4, 0}), 1u);
  EXPECT_EQ(*t.confirmed({1, 0}), 0u);
  EXPECT_NEAR(t.clusters()[1].position.x, (0.9 * 5 + 0.8 * 5.2) / 1.7, 1e-12);
  t.cluster(0).abandoned = true;
  EXPECT_EQ(*t.confirmed({1, 0}), 1u);
  EXPECT_FALSE(t.candidate().has_value());  // both are confirmed
}

TEST(GoalRule, CandidateIsTheMostSightedUnconfirmedCluster) {
  GoalTracker t({1.0, 0.25, 0.5, 3, 1.0, 40});
  t.reset("bed");
  t.observe({det("bed", 0.6, {0, 0, 0}), det("bed", 0.9, {4, 0, 0})}, 0);
  EXPECT_EQ(*t.candidate(), 1u);  // equal cycles, higher weight
  t.observe({det("bed", 0.6, {0, 0, 0})}, 1);
  EXPECT_EQ(*t.candidate(), 0u);  // more cycles
}

TEST(GoalRule, ReachIsSuccessDistanceMinusMargin) {
  GoalRuleOptions o;
  EXPECT_DOUBLE_EQ(o.reach(), 0.75);
  std::string error;
  o.stop_margin = 1.0;
  EXPECT_FALSE(o.is_valid(&error));
  EXPECT_NE(error.find("stop_margin"), std::string::npos);
}

// A reasoner with the knowledge base: "fridge" and "refrigerator" are one category.
TEST(GoalRule, DetectionsAndGoalMeetAsCanonicalCategories) {
  auto reasoner = reasoning::make_reasoner();
  ASSERT_EQ(reasoner->canonical_category("fridge").value_or(""), "refrigerator");
  ASSERT_EQ(reasoner->canonical_category("arm_chair").value_or(""), "armchair");
  GoalTracker t({}, reasoner);
  t.reset("refrigerator");
  EXPECT_EQ(t.observe({det("fridge", 0.9, {1, 0, 0})}, 0), 1);
  EXPECT_EQ(t.observe({det("refrigerator", 0.9, {1, 0, 0})}, 1), 1);
  EXPECT_TRUE(t.confirmed({0, 0}).has_value());
  t.reset("arm_chair");
  EXPECT_EQ(t.observe({det("armchair", 0.9, {1, 0, 0}), det("chair", 0.9, {3, 0, 0})}, 0), 1);
  // Without a reasoner labels are compared as written.
  CategoryMatcher plain;
  plain.reset("refrigerator");
  EXPECT_FALSE(plain.matches("fridge"));
  EXPECT_TRUE(plain.matches("refrigerator"));
}

// `--set planner.confirmations=3` reaches every planner: each reads the same flat keys, and a
// planner that ignored them would accept a bad value.
TEST(GoalRule, EveryPlannerReadsTheSharedKeys) {
  for (const auto& info : registered_policies()) {
    YAML::Node bad;
    bad["confirmations"] = 0;
    EXPECT_THROW(make_policy(info.name, {bad, nullptr, 0}), Error) << info.name;
    YAML::Node good;
    good["confirmations"] = 3;
    good["stop_margin"] = 0.3;
    good["search_distance"] = 40.0;
    good["close_look"] = true;
    good["close_look_distance"] = 1.5;
    EXPECT_NO_THROW(make_policy(info.name, {good, nullptr, 0})) << info.name;
    YAML::Node far;
    far["close_look_distance"] = 25.0;  // beyond the 20 m bound
    EXPECT_THROW(make_policy(info.name, {far, nullptr, 0}), Error) << info.name;
  }
}

}  // namespace
}  // namespace ssr::planning
