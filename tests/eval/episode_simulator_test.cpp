// SPDX-License-Identifier: Apache-2.0
// The episode world stepped from outside: the same result as run_episode, the step budget, and
// misuse after the end.
#include "ssr/eval/episode_simulator.hpp"

#include <gtest/gtest.h>

#include "eval/two_rooms_episode.hpp"
#include "ssr/core/error.hpp"
#include "ssr/core/random.hpp"
#include "ssr/eval/random_streams.hpp"
#include "ssr/eval/runner.hpp"
#include "ssr/planning/policy.hpp"
#include "ssr/reasoning/reasoner.hpp"
#include "ssr/sim/scene.hpp"

namespace ssr::eval {
namespace {

using test_episodes::two_rooms;

Episode kitchen_to_sofa() { return test_episodes::kitchen_to_sofa("sofa"); }

TEST(EpisodeSimulator, AnOutsideLoopGivesExactlyTheRunEpisodeResult) {
  const Episode e = kitchen_to_sofa();
  auto reasoner = reasoning::make_reasoner();
  const auto reference = run_episode(two_rooms(), e, {"frontier", YAML::Node(), reasoner, "frontier"}, RunOptions{});

  EpisodeSimulator world(two_rooms(), e, RunOptions{});
  auto policy = planning::make_policy("frontier", {YAML::Node(), reasoner, Rng::mix(e.seed, kPolicyStream)});
  policy->reset({"sofa", e.instruction});
  while (!world.done()) world.apply(policy->step(world.observe()));

  EXPECT_EQ(world.termination(), reference.result.termination);
  EXPECT_EQ(world.positions(), reference.positions);
  const auto m = world.metrics();
  EXPECT_EQ(m.success, reference.result.metrics.success);
  EXPECT_EQ(m.steps, reference.result.metrics.steps);
  EXPECT_DOUBLE_EQ(m.spl, reference.result.metrics.spl);
  EXPECT_TRUE(m.success);
}

TEST(EpisodeSimulator, TheBudgetEndsTheEpisodeAfterMaxStepsRobotSteps) {
  RunOptions options;
  options.max_steps = 3;
  EpisodeSimulator world(two_rooms(), kitchen_to_sofa(), options);
  Command forward;
  forward.path = {{2.5, 2.5}};
  int applies = 0;
  while (!world.done()) {
    world.observe();
    const auto outcome = world.apply(forward);
    ++applies;
    EXPECT_EQ(outcome.moved, applies <= 3);
  }
  EXPECT_EQ(applies, 4);  // three steps, then the cycle that finds the budget spent
  EXPECT_EQ(world.termination(), Termination::kMaxSteps);
  EXPECT_EQ(world.positions().size(), 4u);
  EXPECT_EQ(world.metrics().steps, 3);
  EXPECT_FALSE(world.metrics().success);
}

TEST(EpisodeSimulator, StopEndsTheEpisodeAndFurtherUseIsAnError) {
  EpisodeSimulator world(two_rooms(), kitchen_to_sofa(), RunOptions{});
  Command stop;
  stop.stop = true;
  world.observe();
  EXPECT_TRUE(world.apply(stop).done);
  EXPECT_EQ(world.termination(), Termination::kStopped);
  EXPECT_THROW(world.observe(), Error);
  EXPECT_THROW(world.apply(stop), Error);
  EXPECT_FALSE(world.metrics().success);  // stopped in the kitchen, far from the sofa
}

TEST(EpisodeSimulator, AGoalWithNoReachableInstanceIsRefused) {
  Episode e = kitchen_to_sofa();
  e.goal_category = "toilet";
  EXPECT_THROW(EpisodeSimulator(two_rooms(), e, RunOptions{}), Error);
}

}  // namespace
}  // namespace ssr::eval
