// SPDX-License-Identifier: Apache-2.0
// The four paper-faithful switches of issue 11 item 1 (docs/planner.md §2.4, §3.1–3.3), each against
// values computed by hand. All four are off by default; these tests call the rules directly.
#include <gtest/gtest.h>

#include <cmath>

#include "ssr/planning/ssr/region_planner.hpp"
#include "ssr/planning/ssr/regions.hpp"
#include "ssr/planning/ssr/semantic_index.hpp"
#include "ssr/planning/ssr/dynamic_lambdas.hpp"
#include "ssr/planning/ssr/viewpoints.hpp"

namespace ssr::planning::ssr_planner {
namespace {

using mapping::CellState;
using mapping::OccupancyGrid;
using mapping::RegionState;
using mapping::SubregionGrid;

// --- 1. dynamic λ1 / λ2 -------------------------------------------------------------------------

TEST(SsrPaperSwitches, DynamicLambdasFollowTheHorizon) {
  // λ1' = λ1·(1 + u), λ2' = λ2·(1 + min(1, n / n_sat)).
  // u = 0.25, n = 20, n_sat = 40: λ1' = 1.0·1.25 = 1.25, λ2' = 0.2·(1 + 0.5) = 0.3.
  const auto a = dynamic_lambda_weights(1.0, 0.2, 0.25, 20, 40.0);
  EXPECT_DOUBLE_EQ(a.lambda1, 1.25);
  EXPECT_DOUBLE_EQ(a.lambda2, 0.3);
  // n = 100 > n_sat saturates: λ2' = 0.2·2 = 0.4; u = 1 (all unknown): λ1' = 2.
  const auto b = dynamic_lambda_weights(1.0, 0.2, 1.0, 100, 40.0);
  EXPECT_DOUBLE_EQ(b.lambda1, 2.0);
  EXPECT_DOUBLE_EQ(b.lambda2, 0.4);
  // Nothing unknown, no evidence: the configured weights.
  const auto c = dynamic_lambda_weights(1.0, 0.2, 0.0, 0, 40.0);
  EXPECT_DOUBLE_EQ(c.lambda1, 1.0);
  EXPECT_DOUBLE_EQ(c.lambda2, 0.2);
  // λ2 = 0 (tare) stays 0.
  EXPECT_DOUBLE_EQ(dynamic_lambda_weights(1.0, 0.0, 0.5, 40, 40.0).lambda2, 0.0);
}

TEST(SsrPaperSwitches, LocalEvidenceCountsUnknownCellsAndEffectivePoints) {
  // Area [0, 1] x [0, 1] at 0.1 m: the cells whose centres (0.05 .. 0.95) lie inside are x, y = 0..9,
  // 100 cells. 25 of them (x, y = 0..4) are made free, 5 (x = 5..9, y = 0) occupied: 70 unknown,
  // u = 70 / 100 = 0.7.
  OccupancyGrid grid;
  for (int y = 0; y < 5; ++y)
    for (int x = 0; x < 5; ++x) grid.set_cell({x, y}, CellState::kFree);
  for (int x = 5; x < 10; ++x) grid.set_cell({x, 0}, CellState::kOccupied);
  // Points: (0.5, 0.5) I = 0.6 and (0.9, 0.1) I = 0.2 are effective (>= 0.2) and inside; (0.2, 0.2)
  // I = 0.1 is not effective; (3, 3) I = 0.9 lies outside the area: n = 2.
  const SemanticIndex cloud(
      {{{0.5, 0.5}, 0.6, "sink"}, {{0.9, 0.1}, 0.2, "towel"}, {{0.2, 0.2}, 0.1, "chair"}, {{3, 3}, 0.9, "tub"}});
  const LocalEvidence e = local_evidence(grid, cloud, Box2{{0, 0}, {1, 1}}, 0.2);
  EXPECT_EQ(e.cells, 100);
  EXPECT_EQ(e.unknown_cells, 70);
  EXPECT_DOUBLE_EQ(e.unknown_share(), 0.7);
  EXPECT_EQ(e.semantic_points, 2);
}

TEST(SsrPaperSwitches, EvaluatorScoresWithTheCycleLambdas) {
  ViewpointParams p;
  p.rays = 4;
  p.lambda1 = 1.0;
  p.lambda2 = 0.2;
  p.semantic_saturation = 8.0;
  ViewpointEvaluator eval(p, 0.1);
  const int full = eval.max_coverage();
  // Configured: 1.0·1 + 0.2·(4/8) = 1.1. After set_lambdas(1.25, 0.3): 1.25·1 + 0.3·0.5 = 1.4.
  EXPECT_DOUBLE_EQ(eval.score(full, 4), 1.1);
  eval.set_lambdas(1.25, 0.3);
  EXPECT_DOUBLE_EQ(eval.score(full, 4), 1.4);
  EXPECT_DOUBLE_EQ(eval.params().lambda1, 1.25);
}

// --- 2. semantic activation with persistence -----------------------------------------------------

TEST(SsrPaperSwitches, SemanticActivationNeedsKConsecutiveCycles) {
  // Threshold 0.5, K = 3. Values 0.6 0.7 0.4 0.6 0.5 0.6: streaks 1 2 0 1 2 3 (0.5 counts: >=);
  // active only in the last cycle.
  const double values[] = {0.6, 0.7, 0.4, 0.6, 0.5, 0.6};
  const int streaks[] = {1, 2, 0, 1, 2, 3};
  const bool active[] = {false, false, false, false, false, true};
  int streak = 0;
  for (int k = 0; k < 6; ++k) {
    EXPECT_EQ(persistent_activation(streak, values[k], 0.5, 3), active[k]) << "cycle " << k;
    EXPECT_EQ(streak, streaks[k]) << "cycle " << k;
  }
  // K = 1: the first cycle above the threshold activates.
  int s1 = 0;
  EXPECT_TRUE(persistent_activation(s1, 0.9, 0.5, 1));
}

TEST(SsrPaperSwitches, SemanticallyActiveRegionIsListedWithoutGeometricValue) {
  SubregionGrid g(4.0, 8);
  // Region (0, 0): nothing left to see (viewpoint term 0) but S̄_C = 0 + 0.7 = 0.7, semantically active.
  // Region (1, 0): the same scores, not semantically active: dropped as today (viewpoint term 0).
  // Region (2, 0): geometric 0.1 + 0.05 = 0.15 > 0.05: listed as today.
  std::vector<RegionCandidate> c(3);
  c[0].index = {0, 0};
  c[0].score = 0.7;
  c[0].semantic_active = true;
  c[1].index = {1, 0};
  c[1].score = 0.7;
  c[2].index = {2, 0};
  c[2].score = 0.15;
  c[2].viewpoint_term = 0.1;
  const auto list = to_explore_list(c, 0.05, g);
  ASSERT_EQ(list.size(), 2u);
  EXPECT_EQ(list[0].index, (mapping::RegionIndex{0, 0}));  // 0.7 first (descending S̄_C)
  EXPECT_EQ(list[1].index, (mapping::RegionIndex{2, 0}));
  // A worthless region is never listed, semantically active or not.
  g.at({0, 0}).state = RegionState::kWorthless;
  EXPECT_EQ(to_explore_list(c, 0.05, g).size(), 1u);
}

TEST(SsrPaperSwitches, SemanticAnchorIsTheSampleWithTheHighestViewpointSemanticScore) {
  // r_xy = 2. From (1, 1): the only point within 2 m is the sink (1, 0) I = 0.9: S̄_v = 0.9.
  // From (3, 3): the towel (3, 2.5) I = 0.3 only (the sink is 3.6 m away): S̄_v = 0.3.
  // From (3.9, 0.1): the sink at 2.9 m is outside, the towel 2.57 m away: none, S̄_v = 0.
  const SemanticIndex cloud({{{1, 0}, 0.9, "sink"}, {{3, 2.5}, 0.3, "towel"}});
  const auto a = semantic_anchor(cloud, {{3, 3}, {1, 1}, {3.9, 0.1}}, 2.0);
  ASSERT_TRUE(a.has_value());
  EXPECT_EQ(a->x, 1.0);
  EXPECT_EQ(a->y, 1.0);
  EXPECT_FALSE(semantic_anchor(cloud, {}, 2.0).has_value());
  EXPECT_FALSE(semantic_anchor(cloud, {{3.9, 0.1}}, 2.0).has_value());  // no semantic value anywhere
}

// A known, free 16 m x 16 m floor (x, y in [-6, 10)): from any sample in region (0, 0) = [0, 4)² the 4 m
// rays see no unknown cell, so every sample has S_cov = 0 and the region's viewpoint term is 0.
OccupancyGrid paper_known_floor() {
  OccupancyGrid grid;
  for (int y = -60; y < 100; ++y)
    for (int x = -60; x < 100; ++x) grid.set_cell({x, y}, CellState::kFree);
  return grid;
}

const RegionCandidate* paper_find(const std::vector<RegionCandidate>& list, const mapping::RegionIndex& r) {
  for (const auto& c : list) {
    if (c.index == r) return &c;
  }
  return nullptr;
}

TEST(SsrPaperSwitches, RegionPlannerActivatesASemanticRegionAfterKReplans) {
  // A sink (2, 2) with I = 0.9 at the centre of region (0, 0): phase one (circumcircle 2.83 m) returns
  // 0.9 > 0.8, so the region's semantic score is 0.9 >= 0.5 every replan. Nothing is left to see
  // there (viewpoint term 0), so by default it is never listed (regions at the floor's edge, which see
  // the unknown beyond it, are listed as usual and do not matter here).
  // With semantic_activation, K = 3: listed from the third replan on, with a sample as its anchor.
  const OccupancyGrid grid = paper_known_floor();
  const SubregionGrid regions(4.0, 8);
  const SemanticIndex cloud({{{2, 2}, 0.9, "sink"}});
  SsrOptions o;
  o.global_regions_per_cycle = 100;  // every region re-sampled each replan
  o.global_samples_per_region = 20;
  o.semantic_activation = true;
  o.activation_persistence_cycles = 3;
  const ViewpointEvaluator eval(ViewpointParams{}, grid.resolution());
  const Box2 horizon{{50, 50}, {51, 51}};  // holds no region centre: every region is sampled globally
  for (const bool on : {false, true}) {
    o.semantic_activation = on;
    RegionPlanner planner(o);
    Rng rng(7);
    for (int cycle = 1; cycle <= 4; ++cycle) {
      planner.update(grid, regions, nullptr, cloud, eval, ViewpointSet{}, horizon, {2, 2}, rng, cycle);
      const RegionRecord* r = planner.record({0, 0});
      ASSERT_NE(r, nullptr);
      EXPECT_EQ(r->viewpoint_term, 0.0);
      EXPECT_EQ(r->semantic.phase, 1);
      EXPECT_DOUBLE_EQ(r->semantic.value, 0.9);
      const bool listed = on && cycle >= 3;
      const RegionCandidate* c = paper_find(planner.to_explore(), {0, 0});
      ASSERT_EQ(c != nullptr, listed) << "semantic_activation " << on << " cycle " << cycle;
      if (listed) {
        EXPECT_TRUE(c->semantic_active);
        ASSERT_TRUE(r->anchor.has_value());
        EXPECT_EQ(regions.region_of(*r->anchor), (mapping::RegionIndex{0, 0}));
        EXPECT_EQ(planner.semantic_streak({0, 0}), cycle);
      }
    }
  }
  // Once the robot has entered the region (coverage memory: active) it is not listed any more.
  SubregionGrid entered(4.0, 8);
  entered.at({0, 0}).state = RegionState::kActive;
  RegionPlanner planner(o);
  Rng rng(7);
  for (int cycle = 1; cycle <= 4; ++cycle) {
    planner.update(grid, entered, nullptr, cloud, eval, ViewpointSet{}, horizon, {2, 2}, rng, cycle);
  }
  EXPECT_EQ(paper_find(planner.to_explore(), {0, 0}), nullptr);
}

// Its keys, on the same floor: region (0, 0) is listed after activation_persistence_cycles replans
// at or above semantic_activation_threshold; with a threshold above its 0.9, never.
TEST(SsrPaperSwitches, ActivationKeysSetWhenAndWhetherTheRegionIsListed) {
  const OccupancyGrid grid = paper_known_floor();
  const SubregionGrid regions(4.0, 8);
  const SemanticIndex cloud({{{2, 2}, 0.9, "sink"}});
  const ViewpointEvaluator eval(ViewpointParams{}, grid.resolution());
  const Box2 horizon{{50, 50}, {51, 51}};
  auto first_listed = [&](int k, double threshold) {
    SsrOptions o;
    o.global_regions_per_cycle = 100;
    o.global_samples_per_region = 20;
    o.semantic_activation = true;
    o.activation_persistence_cycles = k;
    o.semantic_activation_threshold = threshold;
    RegionPlanner planner(o);
    Rng rng(7);
    for (int cycle = 1; cycle <= 5; ++cycle) {
      planner.update(grid, regions, nullptr, cloud, eval, ViewpointSet{}, horizon, {2, 2}, rng, cycle);
      if (paper_find(planner.to_explore(), {0, 0})) return cycle;
    }
    return 0;
  };
  EXPECT_EQ(first_listed(3, 0.5), 3);  // the defaults
  EXPECT_EQ(first_listed(1, 0.5), 1);
  EXPECT_EQ(first_listed(3, 0.95), 0);
}

// Not a paper switch, on the same floor: the regions at its edge see the unknown beyond it and are
// listed; none scores activation_threshold = 2 (a viewpoint term and a semantic score of at most 1).
TEST(SsrRegions, TheActivationThresholdBoundsTheToExploreList) {
  const OccupancyGrid grid = paper_known_floor();
  const SubregionGrid regions(4.0, 8);
  const ViewpointEvaluator eval(ViewpointParams{}, grid.resolution());
  const Box2 horizon{{50, 50}, {51, 51}};
  for (const double threshold : {SsrOptions{}.activation_threshold, 2.0}) {
    SsrOptions o;
    o.global_regions_per_cycle = 100;
    o.global_samples_per_region = 20;
    o.activation_threshold = threshold;
    RegionPlanner planner(o);
    Rng rng(7);
    planner.update(grid, regions, nullptr, SemanticIndex(), eval, ViewpointSet{}, horizon, {2, 2}, rng, 1);
    EXPECT_EQ(planner.to_explore().empty(), threshold == 2.0) << threshold;
  }
}

// Not a paper switch, on the same floor: regions outside the local horizon are re-sampled
// global_regions_per_cycle at a time, least recently sampled first, global_samples_per_region
// viewpoints each.
TEST(SsrRegions, RegionsOutsideTheHorizonAreResampledInTurns) {
  const OccupancyGrid grid = paper_known_floor();
  const SubregionGrid regions(4.0, 8);
  const ViewpointEvaluator eval(ViewpointParams{}, grid.resolution());
  const Box2 horizon{{50, 50}, {51, 51}};
  SsrOptions o;
  o.global_regions_per_cycle = 3;
  o.global_samples_per_region = 5;
  RegionPlanner planner(o);
  Rng rng(7);
  std::int64_t evaluations = 0;
  for (int cycle = 1; cycle <= 3; ++cycle) {
    planner.update(grid, regions, nullptr, SemanticIndex(), eval, ViewpointSet{}, horizon, {2, 2}, rng, cycle);
    int refreshed = 0, samples = 0;
    for (int y = -4; y <= 4; ++y) {
      for (int x = -4; x <= 4; ++x) {
        const RegionRecord* r = planner.record({x, y});
        if (!r || r->sampled_cycle != cycle) continue;
        ++refreshed;
        samples += r->samples;
        // Regions over the floor ([-6, 10)²) get all theirs; the map's margin has no free cell.
        if (x >= -2 && x <= 2 && y >= -2 && y <= 2) {
          EXPECT_EQ(r->samples, 5) << x << ", " << y;
        }
      }
    }
    EXPECT_EQ(refreshed, 3) << "cycle " << cycle;  // a different three each cycle
    evaluations += samples;
    EXPECT_EQ(planner.global_evaluations(), evaluations);
  }
  EXPECT_GE(evaluations, 2 * 15);  // at least two cycles' regions lie over the floor
}

// --- 3. semantic density over object instances ---------------------------------------------------

TEST(SsrPaperSwitches, InstancesMergeSameLabelPointsAroundTheStrongestSeed) {
  // Descending strength: sink (0, 0) 0.9 seeds sink #1; sink (0.3, 0) 0.8 is 0.3 m from it: joins;
  // sink (2, 0) 0.7 is 2 m from seed #1 > 1 m: seeds sink #2; towel (0.2, 0) 0.5: another label,
  // seeds towel #3; sink (1.2, 0) 0.4: 1.2 m from #1 but 0.8 m from #2: belongs to #2.
  // Three instances, at their seeds, with the seeds' strengths.
  const SemanticIndex pts({{{0, 0}, 0.9, "sink"},
                           {{0.3, 0}, 0.8, "sink"},
                           {{2, 0}, 0.7, "sink"},
                           {{0.2, 0}, 0.5, "towel"},
                           {{1.2, 0}, 0.4, "sink"}});
  const SemanticIndex inst = SemanticIndex::instances_of(pts, 1.0);
  ASSERT_EQ(inst.points().size(), 3u);
  EXPECT_EQ(inst.points()[0].position.x, 0.0);
  EXPECT_EQ(inst.points()[0].relevance, 0.9);
  EXPECT_EQ(inst.points()[1].position.x, 2.0);
  EXPECT_EQ(inst.points()[1].relevance, 0.7);
  EXPECT_EQ(inst.points()[2].label, "towel");
  // No chaining: (0.9, 0) joins (0, 0); (1.8, 0) is 1.8 m from that seed: a second instance.
  const SemanticIndex chain({{{0, 0}, 0.9, "bed"}, {{0.9, 0}, 0.8, "bed"}, {{1.8, 0}, 0.7, "bed"}});
  EXPECT_EQ(SemanticIndex::instances_of(chain, 1.0).points().size(), 2u);
}

TEST(SsrPaperSwitches, DensityOverInstancesCountsObjectsNotDetections) {
  // The cloud above; viewpoint (0, 0), r = 1.5. Points: (0, 0), (0.3, 0), (0.2, 0), (1.2, 0) are
  // within 1.5 m, all effective: S_sem-density = 4. Instances: sink #1 (0, 0) and towel #3 (0.2, 0)
  // within 1.5 m, sink #2 at (2, 0) is not: 2.
  const SemanticIndex pts({{{0, 0}, 0.9, "sink"},
                           {{0.3, 0}, 0.8, "sink"},
                           {{2, 0}, 0.7, "sink"},
                           {{0.2, 0}, 0.5, "towel"},
                           {{1.2, 0}, 0.4, "sink"}});
  const SemanticIndex inst = SemanticIndex::instances_of(pts, 1.0);
  ViewpointParams p;
  p.rays = 4;
  p.semantic_radius = 1.5;
  p.effective_relevance = 0.2;
  const ViewpointEvaluator eval(p, 0.1);
  const OccupancyGrid grid;
  EXPECT_EQ(eval.evaluate(grid, nullptr, pts, {0, 0}).semantic_count, 4);
  EXPECT_EQ(eval.evaluate(grid, nullptr, inst, {0, 0}).semantic_count, 2);
}

// --- 4. S̄_C as written ----------------------------------------------------------------------------

TEST(SsrPaperSwitches, RegionScoreAsWrittenSumsBothTermsOverTheViewpoints) {
  // Screened viewpoints with S_viewpoint 0.5, 0.3 and S̄_v 0.6, 0.2; weight 1:
  // S̄_C = (0.5 + 0.6) + (0.3 + 0.2) = 1.6. Weight 0.5: 0.8 + 0.5·0.8 = 1.2.
  EXPECT_NEAR(region_score_as_written({0.5, 0.3}, {0.6, 0.2}, 1.0), 1.6, 1e-12);
  EXPECT_NEAR(region_score_as_written({0.5, 0.3}, {0.6, 0.2}, 0.5), 1.2, 1e-12);
  EXPECT_EQ(region_score_as_written({}, {}, 1.0), 0.0);
  // Our reading of the same region with 10 samples drawn (2 screened), region S̄_v 0.4:
  // 0.8 / 10 + 0.4 = 0.48.
  EXPECT_NEAR(region_score(region_viewpoint_term({0.5, 0.3}, 10), 0.4), 0.48, 1e-12);
}

}  // namespace
}  // namespace ssr::planning::ssr_planner
