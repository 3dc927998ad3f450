// SPDX-License-Identifier: Apache-2.0
#include "ssr/eval/episode_outcome.hpp"

#include <gtest/gtest.h>

#include "ssr/eval/episode_simulator.hpp"
#include "ssr/eval/result.hpp"
#include "two_rooms_episode.hpp"

namespace ssr::eval {
namespace {

// two_rooms.json: objects 1 (chair, kitchen r0 at 1, 1.5), 2 (sofa, living room r1 at 2, 6.4).
constexpr int kChair = 1;
constexpr int kSofa = 2;

Detection labelled(const std::string& category, Vec3 at) {
  Detection d;
  d.category = category;
  d.confidence = 0.8;
  d.position = at;
  d.pixel_count = 2000;
  return d;
}

OutcomeWatch sofa_watch() { return OutcomeWatch(test_episodes::two_rooms(), "sofa"); }

TEST(EpisodeOutcome, AStopAtAChairLabelledSofaIsAWrongObjectNamingTheChair) {
  auto watch = sofa_watch();
  watch.on_detections({labelled("sofa", {1, 1.5, 0.45})}, {kChair}, 3, 1.0);
  const auto o = watch.classify(false, Termination::kStopped, false, {{2.5, 1.2}, {1.5, 1.5}});
  EXPECT_EQ(o.failure, FailureClass::kWrongObject);
  EXPECT_EQ(o.stopped_at, "chair");
  EXPECT_NEAR(o.stopped_at_distance, 0.5, 1e-9);
  EXPECT_EQ(describe_outcome(o, "sofa"), "stopped 0.50 m from a chair that the detector reported as a sofa: not the goal");
  EXPECT_FALSE(o.true_sighting.reached());  // a chair labelled sofa is not a true sighting
}

TEST(EpisodeOutcome, ARealGoalOffItsViewPointsIsANearMissAndAFalsePositiveAPhantom) {
  auto watch = sofa_watch();
  watch.on_detections({labelled("sofa", {2, 6.4, 0.4}), labelled("sofa", {3, 2, 0.5})}, {kSofa, -1}, 4, 2.5);
  const auto near = watch.classify(false, Termination::kStopped, false, {{2.0, 5.6}});
  EXPECT_EQ(near.failure, FailureClass::kNearMiss);
  EXPECT_EQ(near.stopped_at, "sofa");
  EXPECT_NEAR(near.stopped_at_distance, 0.8, 1e-9);
  const auto phantom = watch.classify(false, Termination::kStopped, false, {{3.0, 2.3}});
  EXPECT_EQ(phantom.failure, FailureClass::kPhantom);
  EXPECT_EQ(phantom.stopped_at, "");
  EXPECT_NEAR(phantom.stopped_at_distance, 0.3, 1e-9);
  // The true sighting is the first detection of the sofa with its own label: step 4 at 2.5 m.
  EXPECT_EQ(near.true_sighting.step, 4);
  EXPECT_DOUBLE_EQ(near.true_sighting.path_length, 2.5);
}

TEST(EpisodeOutcome, StoppingFarFromAnySightingOrSayingSoIsGivingUp) {
  auto watch = sofa_watch();
  watch.on_detections({labelled("sofa", {1, 1.5, 0.45})}, {kChair}, 1, 0.0);
  // 2.06 m from the only sighting: beyond kStoppedAtRadius.
  EXPECT_EQ(watch.classify(false, Termination::kStopped, false, {{3.0, 2.0}}).failure, FailureClass::kGaveUp);
  // A give-up stop is one wherever it happens.
  EXPECT_EQ(watch.classify(false, Termination::kStopped, true, {{1.2, 1.5}}).failure, FailureClass::kGaveUp);
  EXPECT_EQ(watch.classify(true, Termination::kStopped, false, {{1.2, 1.5}}).failure, FailureClass::kSuccess);
}

TEST(EpisodeOutcome, RunningOutOfStepsIsStuckWhenTheLastFiftyStepsMovedLessThanAMetre) {
  const auto watch = sofa_watch();
  std::vector<Vec2> moving, idle;
  for (int i = 0; i <= 60; ++i) {
    moving.push_back({1.0 + 0.05 * i, 1.0});               // 0.05 m a step: 2.5 m over the last 50
    idle.push_back({1.0 + (i < 10 ? 0.2 * i : 2.0), 1.0});  // moved early, then 0 m over the last 50
  }
  EXPECT_EQ(watch.classify(false, Termination::kMaxSteps, false, moving).failure, FailureClass::kBudget);
  EXPECT_EQ(watch.classify(false, Termination::kMaxSteps, false, idle).failure, FailureClass::kStuck);
}

TEST(EpisodeOutcome, MilestonesRecordTheFirstStepAndPathLength) {
  auto watch = sofa_watch();
  watch.on_position({2.0, 1.0}, 0, 0.0, 6.0);   // kitchen, far
  watch.on_position({2.0, 3.5}, 7, 2.5, 2.6);   // living room (holds the sofa): first goal room
  watch.on_position({2.0, 4.0}, 9, 3.0, 1.9);   // within 2 m of a view point
  watch.on_position({2.0, 4.5}, 11, 3.5, 1.4);
  EXPECT_EQ(watch.goal_room().step, 7);
  EXPECT_DOUBLE_EQ(watch.goal_room().path_length, 2.5);
  EXPECT_EQ(watch.near_goal().step, 9);
  EXPECT_DOUBLE_EQ(watch.near_goal().path_length, 3.0);
  // The goal's own instance mislabelled as a chair is not a sighting of the goal either.
  watch.on_detections({labelled("chair", {2, 6.4, 0.4})}, {kSofa}, 12, 4.0);
  EXPECT_FALSE(watch.true_sighting().reached());
}

TEST(EpisodeOutcome, AGiveUpStopIsClassifiedAsGivingUp) {
  const auto& truth = test_episodes::two_rooms();
  EpisodeSimulator world(truth, test_episodes::kitchen_to_sofa("Find the sofa"), RunOptions{});
  world.observe();
  Command give_up{{}, true, "no target left"};
  give_up.stop_kind = StopKind::kGiveUp;
  world.apply(give_up);
  EXPECT_EQ(world.outcome(world.metrics()).failure, FailureClass::kGaveUp);
}

TEST(EpisodeOutcome, FailureClassesRoundTripThroughResultLines) {
  EpisodeResult r;
  r.planner = "ssr";
  r.episode_id = "e1";
  r.metrics.steps = 40;
  r.outcome.failure = FailureClass::kWrongObject;
  r.outcome.stopped_at = "stool";
  r.outcome.stopped_at_distance = 0.6;
  r.outcome.true_sighting = {12, 3.25};
  const auto back = result_from_json_line(result_to_json_line(r), "test");
  EXPECT_EQ(back.outcome.failure, FailureClass::kWrongObject);
  EXPECT_EQ(back.outcome.stopped_at, "stool");
  EXPECT_DOUBLE_EQ(back.outcome.stopped_at_distance, 0.6);
  EXPECT_EQ(back.outcome.true_sighting.step, 12);
  EXPECT_DOUBLE_EQ(back.outcome.true_sighting.path_length, 3.25);
  EXPECT_FALSE(back.outcome.near_goal.reached());
  // A first sighting after the last step cannot be.
  r.outcome.true_sighting.step = 41;
  EXPECT_THROW(result_from_json_line(result_to_json_line(r), "test"), Error);
  // Lines written before failure classes read as unclassified.
  std::string old = result_to_json_line(EpisodeResult{});
  old = old.substr(0, old.find(",\"failure\"")) + "}";
  EXPECT_EQ(result_from_json_line(old, "old").outcome.failure, FailureClass::kUnclassified);
}

TEST(EpisodeOutcome, AnEpisodeRunRecordsItsFailureClassAndFirstSightings) {
  const auto& truth = test_episodes::two_rooms();
  const Episode e = test_episodes::kitchen_to_sofa("Find the sofa");
  PlannerSpec oracle{"oracle", {}, nullptr, ""};
  RunOptions options;
  const auto run = run_episode(truth, e, oracle, options);
  ASSERT_TRUE(run.result.metrics.success);
  EXPECT_EQ(run.result.outcome.failure, FailureClass::kSuccess);
  EXPECT_TRUE(run.result.outcome.near_goal.reached());
  EXPECT_TRUE(run.result.outcome.goal_room.reached());
  EXPECT_TRUE(run.result.outcome.true_sighting.reached());
  EXPECT_LE(run.result.outcome.true_sighting.step, run.result.metrics.steps);
}

}  // namespace
}  // namespace ssr::eval
