// SPDX-License-Identifier: Apache-2.0
// The stop decision of every planner: evidence fusion (hand-computed beliefs), its bounded terms,
// and the ladder's states (found, rejected and reconsidered, verification, budget, give up).
#include "ssr/planning/stop_decision.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "ssr/core/config.hpp"
#include "ssr/core/error.hpp"
#include "ssr/reasoning/reasoner.hpp"

namespace ssr::planning {
namespace {

constexpr double kHit = 1.4 * 0.9;  // hit_log_odds · confidence 0.9, close and large: weight 1

Detection det(const std::string& c, double conf, Vec2 p, int pixels = 20000) { return {c, conf, {p.x, p.y, 0.5}, pixels}; }

Observation frame(Pose2 pose, std::vector<Detection> detections) {
  Observation o;
  o.pose = pose;
  o.detections = std::move(detections);
  return o;
}

mapping::OccupancyGrid open_floor() {
  mapping::OccupancyGrid g;
  g.mark_free_disc({1, 0}, 4.0);
  return g;
}

TargetEvidence evidence(std::shared_ptr<reasoning::Reasoner> reasoner = nullptr) {
  return TargetEvidence({}, {}, CameraModel{5.0, 79.0}, std::move(reasoner));
}

TEST(TargetEvidence, DetectionWeightIsConfidenceTimesDistanceTimesSize) {
  auto e = evidence();
  EXPECT_DOUBLE_EQ(e.detection_weight(0.8, 1.0, 20000), 0.8);
  // 3.5 m: 1 - (3.5 - 2) / (5 - 2) · (1 - 0.3) = 0.65.
  EXPECT_NEAR(e.detection_weight(0.8, 3.5, 20000), 0.8 * 0.65, 1e-12);
  EXPECT_NEAR(e.distance_weight(5.0), 0.3, 1e-12);
  EXPECT_NEAR(e.distance_weight(9.0), 0.3, 1e-12);  // beyond the camera's range
  // COCO sizes: 32² px or fewer weigh 0.4; 3072 px is half way (in log) to 96² px: 0.4 + 0.5 · 0.6.
  EXPECT_NEAR(e.detection_weight(1.0, 1.0, 1024), 0.4, 1e-12);
  EXPECT_NEAR(e.detection_weight(1.0, 1.0, 3072), 0.7, 1e-12);
}

TEST(TargetEvidence, ContextAndConfusionTermsAreBounded) {
  auto e = evidence();
  EXPECT_DOUBLE_EQ(e.context_term(std::nullopt), 0.0);
  EXPECT_NEAR(e.context_term(0.9), 0.6, 1e-12);
  EXPECT_NEAR(e.context_term(0.0), -0.3, 1e-12);
  EXPECT_NEAR(e.context_term(7.0), 0.7, 1e-12);  // clamped to relevance 1
  auto kb = evidence(reasoning::make_reasoner());
  // Toilet look-alikes in data/knowledge/confusable.yaml: sink 0.1, bathtub, laundry basket and
  // trash can 0.05 each: -ln(1 + 0.25).
  kb.reset("toilet");
  EXPECT_NEAR(kb.confusion(), -std::log(1.25), 1e-12);
  // Chair: stool 0.3, office chair 0.3, armchair 0.2, bench, ottoman, high chair 0.1: Σ = 1.1,
  // capped at 1: -ln 2, the bound.
  kb.reset("chair");
  EXPECT_NEAR(kb.confusion(), -std::log(2.0), 1e-12);
  kb.reset("fire_extinguisher");
  EXPECT_DOUBLE_EQ(kb.confusion(), 0.0);
}

TEST(TargetEvidence, HitsAddUpPerDirectionUpToTheCap) {
  auto e = evidence(reasoning::make_reasoner());
  e.reset("toilet");
  const auto grid = open_floor();
  e.observe(frame({0, 0, 0}, {det("toilet", 0.9, {1, 0})}), grid, 0);
  ASSERT_EQ(e.candidates().size(), 1u);
  EXPECT_NEAR(e.candidates()[0].log_odds, kHit - std::log(1.25), 1e-12);
  e.observe(frame({0, 0, 0}, {det("toilet", 0.9, {1, 0}), det("toilet", 0.8, {1.1, 0})}), grid, 1);
  // One vote per frame; the same direction twice: 2.52 clamped to 2.5.
  EXPECT_NEAR(e.candidates()[0].log_odds, 2.5 - std::log(1.25), 1e-12);
  EXPECT_EQ(e.candidates()[0].detections, 2);
  // From the other side: a new direction adds in full.
  e.observe(frame({2, 0, M_PI}, {det("toilet", 0.9, {1, 0})}), grid, 2);
  EXPECT_NEAR(e.candidates()[0].log_odds, 2.5 + kHit - std::log(1.25), 1e-12);
  EXPECT_EQ(e.candidates()[0].directions(), 2);
  // Weighted mean position: (0.9 · 1 + 0.9 · 1 + 0.8 · 1.1 + 0.9 · 1) / 3.5.
  EXPECT_NEAR(e.candidates()[0].position.x, (2.7 + 0.88) / 3.5, 1e-12);
}

TEST(TargetEvidence, AFrameThatShouldHaveSeenItAndDidNotCountsAgainst) {
  auto e = evidence();
  e.reset("chair");
  auto grid = open_floor();
  e.observe(frame({0, 0, 0}, {det("chair", 0.9, {1, 0})}), grid, 0);
  e.observe(frame({0, 0, 0}, {}), grid, 1);  // in view, 1 m, unoccluded: -1.2
  EXPECT_NEAR(e.candidates()[0].log_odds, kHit - 1.2, 1e-12);
  EXPECT_EQ(e.candidates()[0].misses, 1);
  e.observe(frame({0, 0, M_PI / 2}, {}), grid, 2);  // looking away: no evidence
  grid.set_cell(grid.to_index({0.5, 0}), mapping::CellState::kOccupied);
  e.observe(frame({0, 0, 0}, {}), grid, 3);  // occluded on the planner's map: none either
  grid.set_cell(grid.to_index({0.5, 0}), mapping::CellState::kFree);
  // From 3.5 m (robot at -2.5, 0): weight 0.65.
  e.observe(frame({-2.5, 0, 0}, {}), grid, 4);
  EXPECT_NEAR(e.candidates()[0].log_odds, kHit - 1.2 - 1.2 * 0.65, 1e-12);
  EXPECT_EQ(e.candidates()[0].misses, 2);
}

TEST(TargetEvidence, AMissOfACandidateThatShouldFillTheFrameCountsLess) {
  auto e = evidence();
  e.reset("sofa");
  const auto grid = open_floor();
  // From 2 m it fills 0.3 of the 640 x 480 frame: 0.3 · 2² = 1.2 of the frame at 1 m.
  e.observe(frame({0, 0, 0}, {det("sofa", 0.9, {2, 0}, 92160)}), grid, 0);
  EXPECT_NEAR(e.candidates()[0].share_at_1m, 1.2, 1e-12);
  EXPECT_NEAR(e.truncation_weight(e.candidates()[0], 2.0), 1.0, 1e-12);
  // From 1 m it should fill 1.2 frames: truncated, a miss counts 0.3 / 1.2 = 0.25 of 1.2.
  e.observe(frame({1, 0, 0}, {}), grid, 1);
  EXPECT_NEAR(e.candidates()[0].log_odds, kHit - 1.2 * 0.25, 1e-12);
  // From 2 m again: in full.
  e.observe(frame({0, 0, 0}, {}), grid, 2);
  EXPECT_NEAR(e.candidates()[0].log_odds, kHit - 1.2 * 0.25 - 1.2, 1e-12);
  EXPECT_EQ(e.candidates()[0].misses, 2);
  // A detection that reports more pixels than the frame holds (a ROS 2 detection carries no
  // support) says nothing about size: a miss from close by counts in full.
  auto unknown = evidence();
  unknown.reset("sofa");
  unknown.observe(frame({0, 0, 0}, {det("sofa", 0.9, {2, 0}, 1 << 30)}), grid, 0);
  EXPECT_DOUBLE_EQ(unknown.candidates()[0].share_at_1m, 0.0);
  unknown.observe(frame({1, 0, 0}, {}), grid, 1);
  EXPECT_NEAR(unknown.candidates()[0].log_odds, kHit - 1.2, 1e-12);
}

TEST(TargetEvidence, AnotherLabelOnTheCandidateCountsAgainstMoreForALookAlike) {
  const auto grid = open_floor();
  auto plain = evidence();
  plain.reset("chair");
  plain.observe(frame({0, 0, 0}, {det("chair", 0.9, {1, 0}), det("stool", 0.9, {1.1, 0})}), grid, 0);
  EXPECT_NEAR(plain.candidates()[0].log_odds, kHit - 1.1 * 0.9, 1e-12);
  auto kb = evidence(reasoning::make_reasoner());
  kb.reset("chair");
  kb.observe(frame({0, 0, 0}, {det("chair", 0.9, {1, 0}), det("stool", 0.9, {1.1, 0})}), grid, 0);
  EXPECT_NEAR(kb.candidates()[0].log_odds, kHit - 1.8 * 0.9 - std::log(2.0), 1e-12);
  EXPECT_EQ(kb.candidates()[0].looked_like(), "stool");
  // Farther than other_label_radius: context, not a vote.
  kb.observe(frame({0, 0, 0}, {det("table", 0.9, {1.6, 0})}), grid, 1);
  EXPECT_EQ(kb.candidates()[0].other_votes, 1);
}

TEST(TargetEvidence, TargetDetectionsWithinMergeRadiusAreOneCandidate) {
  const auto grid = open_floor();
  for (const double radius : {1.0, 2.0}) {
    GoalRuleOptions rule;
    rule.merge_radius = radius;
    TargetEvidence e({}, rule, CameraModel{5.0, 79.0}, nullptr);
    e.reset("chair");
    e.observe(frame({0, 0, 0}, {det("chair", 0.9, {2, 0})}), grid, 0);
    e.observe(frame({0, 0, 0}, {det("chair", 0.9, {2, 1.5})}), grid, 1);  // 1.5 m from the first
    EXPECT_EQ(e.candidates().size(), radius == 1.0 ? 2u : 1u) << radius;
  }
}

TEST(TargetEvidence, RelatedObjectsAroundACandidateAreContext) {
  auto reasoner = reasoning::make_reasoner();
  auto e = evidence(reasoner);
  e.reset("toilet");
  const auto grid = open_floor();
  e.observe(frame({0, 0, 0}, {det("toilet", 0.9, {1, 0}), det("bathtub", 0.9, {2.5, 0})}), grid, 0);
  const double r = *reasoner->relevance("toilet", {"bathtub"}).front().score;
  ASSERT_GT(r, 0.3);  // a bathroom object
  EXPECT_NEAR(e.candidates()[0].context, r - 0.3, 1e-12);
  EXPECT_NEAR(e.candidates()[0].log_odds, kHit - std::log(1.25) + (r - 0.3), 1e-12);
}

StopDecision decision(EpisodeBudget budget = {}) {
  SensorDescription sensor;
  sensor.camera_range = 5.0;
  sensor.camera_fov_deg = 79.0;
  return StopDecision({}, nullptr, sensor, budget);
}

mapping::DistanceField field_from(const mapping::OccupancyGrid& grid, const Vec2& robot) {
  mapping::DistanceField f;
  f.compute(grid, robot, {});
  return f;
}

TEST(StopDecision, StopsFoundAtATrustedCandidateAndGivesUpWithNone) {
  auto s = decision();
  s.reset({"chair", "a chair"});
  const auto grid = open_floor();
  const auto field = field_from(grid, {0, 0});
  EXPECT_EQ(s.final_command({0, 0, 0}, grid, field, "explored").stop_kind, StopKind::kGiveUp);
  s.reset({"chair", "a chair"});
  s.observe(frame({0.5, 0, 0}, {det("chair", 0.9, {1, 0})}), grid);
  EXPECT_FALSE(s.arrived({0.5, 0}).has_value());  // belief 0.78: not trusted yet
  s.observe(frame({0.5, 0, 0}, {det("chair", 0.9, {1, 0})}), grid);
  const auto c = s.arrived({0.5, 0});  // 2.5 of log-odds: 0.92
  ASSERT_TRUE(c.has_value());
  EXPECT_TRUE(c->stop);
  EXPECT_EQ(c->stop_kind, StopKind::kFound);
  EXPECT_NE(c->reason.find("goal reached: chair, belief 0.92"), std::string::npos) << c->reason;
  EXPECT_FALSE(s.arrived({-1, 0}).has_value());  // not within reach
}

TEST(StopDecision, ARejectedCandidateCountsAgainOnlyAfterNewEvidence) {
  auto s = decision();
  s.reset({"chair", "a chair"});
  const auto grid = open_floor();
  s.observe(frame({0, 0, 0}, {det("chair", 0.9, {1, 0})}), grid);
  for (int i = 0; i < 3; ++i) s.observe(frame({0, 0, 0}, {}), grid);  // 1.26 - 3.6 = -2.34
  const auto& c = s.evidence().candidates()[0];
  EXPECT_TRUE(c.rejected);
  EXPECT_NEAR(c.rejected_at, kHit - 3.6, 1e-12);
  EXPECT_EQ(s.counters().at("candidates_rejected"), 1);
  // From two new directions, two frames each: 2.5 + 2.5 - 2.34 = 2.66 >= ln 9 and >= -2.34 + 1.
  s.observe(frame({2, 0, M_PI}, {det("chair", 0.9, {1, 0})}), grid);
  EXPECT_TRUE(s.evidence().candidates()[0].rejected);
  s.observe(frame({2, 0, M_PI}, {det("chair", 0.9, {1, 0})}), grid);
  s.observe(frame({1, 1.5, -M_PI / 2}, {det("chair", 0.9, {1, 0})}), grid);
  EXPECT_TRUE(s.evidence().candidates()[0].rejected);
  s.observe(frame({1, 1.5, -M_PI / 2}, {det("chair", 0.9, {1, 0})}), grid);
  EXPECT_FALSE(s.evidence().candidates()[0].rejected);
  EXPECT_TRUE(s.trusted(s.evidence().candidates()[0]));
  EXPECT_EQ(s.counters().at("candidates_reconsidered"), 1);
}

TEST(StopDecision, ADoubtfulCandidateGetsAVerificationViewFromCloseBy) {
  auto s = decision();
  s.reset({"chair", "a chair"});
  const auto grid = open_floor();
  // Seen once from 3.5 m: 1.4 · 0.9 · 0.65 = 0.82 of log-odds, belief 0.69.
  s.observe(frame({-1.5, 0, 0}, {det("chair", 0.9, {2, 0})}), grid);
  const auto field = field_from(grid, {-1.5, 0});
  const auto c = s.take_over({-1.5, 0, 0}, grid, field);
  ASSERT_TRUE(c.has_value());
  EXPECT_EQ(s.mode(), "verify");
  ASSERT_FALSE(c->path.empty());
  const double d = distance(c->path.back(), {2, 0});
  EXPECT_LE(d, 2.0 + 0.1);
  EXPECT_GE(d, 0.6 - 0.1);
  EXPECT_EQ(s.counters().at("verify_plans"), 1);
}

TEST(StopDecision, WithTheBudgetRunningOutItGoesToTheBestSupportedCandidate) {
  auto s = decision({40, 0});
  s.reset({"chair", "a chair"});
  const auto grid = open_floor();
  s.observe(frame({0, 0, 0}, {det("chair", 0.9, {3, 0})}), grid);  // belief 0.73
  for (int i = 0; i < 10; ++i) s.observe(frame({0, 0, M_PI}, {}), grid);
  const auto field = field_from(grid, {0, 0});
  // The robot never moved: 0.05 m per cycle assumed; 1.3 · 2.35 m / 0.05 + 20 ≈ 81 > 29 cycles left.
  const auto c = s.take_over({0, 0, M_PI}, grid, field);
  ASSERT_TRUE(c.has_value());
  EXPECT_EQ(s.mode(), "budget");
  EXPECT_EQ(s.counters().at("budget_stops"), 1);
  // Arriving there stops as found, although the candidate was never trusted.
  const auto stop = s.arrived({2.4, 0});
  ASSERT_TRUE(stop.has_value());
  EXPECT_EQ(stop->stop_kind, StopKind::kFound);
  EXPECT_NE(stop->reason.find("best candidate reached"), std::string::npos);
}

// The stop decision as a planner's config builds it: `yaml` read by read_stop_options.
StopDecision decision_from(const std::string& yaml) {
  ConfigReader reader(load_yaml_text(yaml, "test.yaml"), "test.yaml");
  SensorDescription sensor;
  sensor.camera_range = 5.0;
  sensor.camera_fov_deg = 79.0;
  return StopDecision(read_stop_options(reader), nullptr, sensor, {});
}

TEST(StopDecision, ATrustedCandidateWithoutAPathIsAbandonedAfterGiveUpCycles) {
  auto s = decision_from("give_up_cycles: 3");
  s.reset({"chair", "a chair"});
  const auto grid = open_floor();
  s.observe(frame({0.5, 0, 0}, {det("chair", 0.9, {1, 0})}), grid);
  s.observe(frame({0.5, 0, 0}, {det("chair", 0.9, {1, 0})}), grid);
  ASSERT_TRUE(s.trusted(s.evidence().candidates()[0]));
  // The robot where its map does not join the chair's floor (a door closed behind it): no path.
  mapping::OccupancyGrid elsewhere;
  elsewhere.mark_free_disc({-10, 0}, 1.0);
  const auto field = field_from(elsewhere, {-10, 0});
  for (int cycle = 1; cycle <= 3; ++cycle) {
    EXPECT_FALSE(s.take_over({-10, 0, 0}, elsewhere, field).has_value());
    // Trusted for give_up_cycles - 1 cycles without a path, abandoned at the third (the default: 40).
    EXPECT_EQ(s.evidence().candidates()[0].rejected, cycle == 3) << "cycle " << cycle;
  }
  EXPECT_EQ(s.counters().at("targets_abandoned"), 1);
}

TEST(StopDecision, ACandidateIsRejectedAtRejectBelief) {
  for (const char* yaml : {"{}", "reject_belief: 0.05"}) {
    auto s = decision_from(yaml);
    s.reset({"chair", "a chair"});
    const auto grid = open_floor();
    s.observe(frame({0, 0, 0}, {det("chair", 0.9, {1, 0})}), grid);
    for (int i = 0; i < 3; ++i) s.observe(frame({0, 0, 0}, {}), grid);  // 1.26 - 3.6: belief 0.088
    EXPECT_EQ(s.evidence().candidates()[0].rejected, std::string(yaml) == "{}") << yaml;  // 0.2, 0.05
  }
}

// A chair seen once from 1 m, then missed three times in plain view: 1.26 - 3.6, belief 0.088.
void see_a_chair_then_miss_it(StopDecision& s, const mapping::OccupancyGrid& grid) {
  s.observe(frame({0, 0, 0}, {det("chair", 0.9, {1, 0})}), grid);
  for (int i = 0; i < 3; ++i) s.observe(frame({0, 0, 0}, {}), grid);
}

TEST(StopDecision, AtTheEndOfTheLadderARejectedCandidateBeatsGivingUp) {
  for (const char* yaml : {"{}", "rejected_min_belief: 0.1"}) {
    auto s = decision_from(yaml);
    s.reset({"chair", "a chair"});
    const auto grid = open_floor();
    see_a_chair_then_miss_it(s, grid);  // rejected at belief 0.088
    ASSERT_TRUE(s.evidence().candidates()[0].rejected);
    const auto c = s.final_command({-2, 0, 0}, grid, field_from(grid, {-2, 0}), "explored");
    if (std::string(yaml) == "{}") {  // 0.088 >= 0.05: go there
      EXPECT_FALSE(c.stop);
      EXPECT_EQ(s.mode(), "last_candidate");
      EXPECT_NE(c.reason.find("nothing left to explore: best candidate chair, belief 0.09"), std::string::npos)
          << c.reason;
    } else {  // 0.088 < 0.1
      EXPECT_EQ(c.stop_kind, StopKind::kGiveUp) << yaml;
    }
  }
}

TEST(StopDecision, ARejectedLastCandidateWithoutAPathEndsInGivingUp) {
  auto s = decision_from("give_up_cycles: 1");
  s.reset({"chair", "a chair"});
  const auto grid = open_floor();
  see_a_chair_then_miss_it(s, grid);
  mapping::OccupancyGrid elsewhere;
  elsewhere.mark_free_disc({-10, 0}, 1.0);
  const auto field = field_from(elsewhere, {-10, 0});
  // No path to it: the robot gives up, and the candidate is nobody's last resort any more, even
  // where a path would now be found (without that, a planner asked again would try it for ever).
  EXPECT_EQ(s.final_command({-10, 0, 0}, elsewhere, field, "explored").stop_kind, StopKind::kGiveUp);
  EXPECT_EQ(s.final_command({-2, 0, 0}, grid, field_from(grid, {-2, 0}), "explored").stop_kind, StopKind::kGiveUp);
  EXPECT_EQ(s.counters().count("last_candidate_plans"), 0u);
}

TEST(StopDecision, AVerificationThatOutlastsItsTimeoutDecidesOnWhatItHas) {
  auto s = decision_from("verify_timeout_cycles: 5");
  s.reset({"chair", "a chair"});
  const auto grid = open_floor();
  s.observe(frame({-1.5, 0, 0}, {det("chair", 0.9, {2, 0})}), grid);  // belief 0.69: doubtful
  const auto field = field_from(grid, {-1.5, 0});
  ASSERT_TRUE(s.take_over({-1.5, 0, 0}, grid, field).has_value());
  ASSERT_EQ(s.mode(), "verify");
  // The robot never gets to the view spot (facing away, it sees nothing): 5 cycles of verifying,
  // then the doubtful belief decides: rejected (the default waits 60 cycles).
  for (int cycle = 1; cycle <= 6; ++cycle) {
    s.observe(frame({-1.5, 0, M_PI}, {}), grid);
    const auto c = s.take_over({-1.5, 0, M_PI}, grid, field);
    EXPECT_EQ(c.has_value(), cycle < 6) << "cycle " << cycle;
    EXPECT_EQ(s.evidence().candidates()[0].rejected, cycle == 6) << "cycle " << cycle;
  }
  EXPECT_EQ(s.counters().at("verifications_timed_out"), 1);
}

TEST(StopDecision, TheWatchdogMarksAVirtualObstacleAhead) {
  StuckWatchdog w;
  mapping::OccupancyGrid grid;
  grid.mark_free_disc({0, 0}, 2.0);
  const std::vector<Vec2> path{{1, 0}};
  for (int i = 0; i < 4; ++i) EXPECT_FALSE(w.update({0, 0}, path, grid, 0.18, 5, 0.3));
  EXPECT_TRUE(w.update({0.05, 0}, path, grid, 0.18, 5, 0.3));
  // 0.18 + 1.5 · 0.1 = 0.33 m ahead.
  EXPECT_EQ(grid.state(grid.to_index({0.38, 0})), mapping::CellState::kOccupied);
  EXPECT_EQ(grid.state(grid.to_index({-0.3, 0})), mapping::CellState::kFree);
  // Without a path standing still is waiting, not being stuck.
  StuckWatchdog idle;
  for (int i = 0; i < 6; ++i) EXPECT_FALSE(idle.update({0, 0}, {}, grid, 0.18, 5, 0.3));
  // A cycle without a path in between (a goal reached and planned anew) still counts: an
  // approach that replans every cycle against an unseen obstacle is stuck.
  StuckWatchdog replanning;
  for (int i = 0; i < 4; ++i) EXPECT_FALSE(replanning.update({0, 0}, i % 2 ? path : std::vector<Vec2>{}, grid, 0.18, 5, 0.3));
  EXPECT_TRUE(replanning.update({0, 0}, path, grid, 0.18, 5, 0.3));
}

// A 360 deg scan from the robot to a ring of walls 1.5 m away: every ray crosses the cells
// around the robot, the virtual obstacle's among them.
void scan_all_around(mapping::OccupancyGrid& grid, const Vec2& robot) {
  std::vector<Vec3> ring;
  for (int i = 0; i < 360; ++i) {
    const double a = i * M_PI / 180;
    ring.push_back({robot.x + 1.5 * std::cos(a), robot.y + 1.5 * std::sin(a), 0.3});
  }
  grid.integrate({robot.x, robot.y, 0.3}, ring);
}

// Stands still with a path until the watchdog marks its obstacle (stuck_cycles cycles).
void get_stuck(StopDecision& s, mapping::OccupancyGrid& grid) {
  const std::vector<Vec2> path{{1, 0}};
  for (int i = 1; i < s.options().stuck_cycles; ++i) ASSERT_FALSE(s.stuck({0, 0}, path, grid, 0.18));
  ASSERT_TRUE(s.stuck({0.05, 0}, path, grid, 0.18));
}

TEST(StopDecision, TheVirtualObstacleHoldsAgainstALidarUntilTheRobotLeaves) {
  StopDecision s({}, nullptr, {}, {});  // stuck_cycles 20, stuck_distance 0.3
  s.reset(Goal{"chair", "find a chair"});
  mapping::OccupancyGrid grid;
  grid.mark_free_disc({0, 0}, 2.0);
  const Vec2 ahead{0.38, 0};
  get_stuck(s, grid);
  ASSERT_EQ(grid.state(grid.to_index(ahead)), mapping::CellState::kOccupied);
  // Without holding, 12 scans clear it (the evidence a ray removes adds up).
  mapping::OccupancyGrid unheld = grid;
  for (int i = 0; i < 12; ++i) scan_all_around(unheld, {0.05, 0});
  EXPECT_NE(unheld.state(unheld.to_index(ahead)), mapping::CellState::kOccupied);
  // Held: after every scan, at the next plan, while the robot stays within stuck_distance.
  EXPECT_EQ(s.held_obstacles(), 1u);
  for (int i = 0; i < 12; ++i) {
    scan_all_around(grid, {0.1, 0.05});
    EXPECT_FALSE(s.stuck({0.1, 0.05}, {}, grid, 0.18));  // waiting, no path
    EXPECT_EQ(grid.state(grid.to_index(ahead)), mapping::CellState::kOccupied) << "scan " << i;
  }
  // A turn in place restarts the window but keeps the obstacle.
  s.turned_in_place();
  scan_all_around(grid, {0.1, 0.05});
  EXPECT_FALSE(s.stuck({0.1, 0.05}, {}, grid, 0.18));
  EXPECT_EQ(grid.state(grid.to_index(ahead)), mapping::CellState::kOccupied);
  // Gone 0.4 m (> stuck_distance 0.3): let go, and the lidar may clear it.
  EXPECT_FALSE(s.stuck({-0.35, 0}, {{-1, 0}}, grid, 0.18));
  EXPECT_EQ(s.held_obstacles(), 0u);
  for (int i = 0; i < 12; ++i) scan_all_around(grid, {-0.35, 0});
  EXPECT_NE(grid.state(grid.to_index(ahead)), mapping::CellState::kOccupied);
}

TEST(StopDecision, TheVirtualObstacleIsHeldForStuckCyclesAtMost) {
  // A robot that only turns in place behind its obstacle (the only way on, or a look-around)
  // would hold it for ever: after stuck_cycles held cycles the scans decide again.
  StopDecision s({}, nullptr, {}, {});
  s.reset(Goal{"chair", "find a chair"});
  mapping::OccupancyGrid grid;
  grid.mark_free_disc({0, 0}, 2.0);
  get_stuck(s, grid);
  for (int i = 0; i < s.options().stuck_cycles; ++i) {
    s.turned_in_place();
    EXPECT_FALSE(s.stuck({0.05, 0}, {}, grid, 0.18));
    ASSERT_EQ(s.held_obstacles(), 1u) << "cycle " << i;
  }
  EXPECT_FALSE(s.stuck({0.05, 0}, {}, grid, 0.18));
  EXPECT_EQ(s.held_obstacles(), 0u);
  for (int i = 0; i < 12; ++i) scan_all_around(grid, {0.05, 0});
  EXPECT_NE(grid.state(grid.to_index({0.38, 0})), mapping::CellState::kOccupied);
}

TEST(StopDecision, LookingAroundIsNotBeingStuck) {
  // The look-around's waypoint is a path the robot turns toward and never drives to: 25 turns
  // in place are no 5 stuck cycles.
  StopOptions o;
  o.look_around_turns = 25;
  o.stuck_cycles = 5;
  StopDecision s(o, nullptr, {}, {});
  s.reset(Goal{"chair", "find a chair"});
  mapping::OccupancyGrid grid;
  grid.mark_free_disc({0, 0}, 2.0);
  mapping::DistanceField field;
  ASSERT_TRUE(field.compute(grid, {0, 0}));
  for (int i = 0; i < 30; ++i) {
    const auto look = s.last_resort({0, 0, 0.5 * i}, grid, field, true);
    ASSERT_TRUE(look.has_value() || i >= s.options().look_around_turns);
    if (!look) break;
    EXPECT_EQ(s.mode(), "look");
    EXPECT_FALSE(s.stuck({0, 0}, look->path, grid, 0.18));
  }
  EXPECT_EQ(grid.state(grid.to_index({0.38, 0})), mapping::CellState::kFree);
}

TEST(StopDecision, BadOptionsAreRefused) {
  StopOptions o;
  o.reject_belief = 0.6;
  std::string error;
  EXPECT_FALSE(o.is_valid(&error));
  EXPECT_NE(error.find("reject_belief"), std::string::npos);
  EXPECT_THROW(StopDecision(o, nullptr, {}, {}), Error);
  EXPECT_THROW(StopDecision({}, nullptr, {}, {-1, 0}), Error);
}

}  // namespace
}  // namespace ssr::planning
