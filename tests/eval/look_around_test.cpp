// SPDX-License-Identifier: Apache-2.0
// Explorers look around before giving up: in the habitat preset the 79 deg camera cannot see the
// floor within 1.4 m, so at the start every frontier can be unreachable. This start (calibration
// house 1007, episode 02 of docs/benchmark.md) made `frontier` stop after one step before
// look_around_turns existed.
#include <gtest/gtest.h>

#include "habitat_start.hpp"

namespace ssr::eval {
namespace {

EpisodeRun run_start(const std::string& planner, int look_around_turns) {
  const HabitatStart start{1007, "house_medium_1007-02", "chair", "Where is the chair?",
                           {6.975, 7.025, -2.1920994465116315}, 12629561839136376962ull};
  YAML::Node config;
  config["look_around_turns"] = look_around_turns;
  return run_habitat_start(start, planner, config);
}

// Without looking around `planner` gives up within 12 steps with `give_up_reason`; with it, it
// turns, drives on and ends otherwise.
void expect_looks_around_instead_of(const std::string& planner, const std::string& give_up_reason) {
  const auto gives_up = run_start(planner, 0);
  EXPECT_LE(gives_up.result.metrics.steps, 12) << "the start no longer shows the problem";
  EXPECT_EQ(gives_up.result.stop_reason, give_up_reason);
  const auto looks = run_start(planner, 12);
  std::printf("%s: %s in %d steps (without looking around: %d steps)\n", planner.c_str(),
              looks.result.metrics.success ? "success" : "failure", looks.result.metrics.steps,
              gives_up.result.metrics.steps);
  EXPECT_GT(looks.result.metrics.steps, 12);
  EXPECT_NE(looks.result.stop_reason, give_up_reason);
  EXPECT_GT(looks.result.counters.at("look_around_turns"), 0);
}

TEST(LookAround, ANarrowCameraLooksAroundInsteadOfGivingUpAtTheStart) {
  expect_looks_around_instead_of("frontier", "no reachable exploration target");
}

// `ssr` has the same key and the same behaviour (it gave up on this start after 1 step).
TEST(LookAround, SsrLooksAroundTooBeforeCallingExplorationComplete) {
  expect_looks_around_instead_of("ssr", "exploration complete: no frontier or active region left");
}

}  // namespace
}  // namespace ssr::eval
