// SPDX-License-Identifier: Apache-2.0
// The squeeze end to end (planning/gap_squeeze.hpp): on this tuning start (house 706, episode 01
// of the `tune` split) the only way out of the bedroom passes about 0.5 m between the bed and a bin.
// The planner's map, 0.1 m cells inflated by 0.18 + 0.05 m, closes it; the robot, 0.36 m wide,
// fits. Without the squeeze `ssr_geometric` (then named `tare`) and `frontier` called the house
// explored after 42 and 22 steps.
#include <gtest/gtest.h>

#include "habitat_start.hpp"

namespace ssr::eval {
namespace {

EpisodeRun run_start(const std::string& planner, bool squeeze) {
  const HabitatStart start{706, "house_medium_0706-01", "chair", "Someone might need a chair",
                           {2.675, 6.975, -1.5164283450156573}, 405045807447447072ull};
  YAML::Node config;
  config["squeeze_through_gaps"] = squeeze;
  return run_habitat_start(start, planner, config);
}

void expect_squeezes_instead_of(const std::string& planner, const std::string& give_up_reason) {
  const auto gives_up = run_start(planner, false);
  EXPECT_LE(gives_up.result.metrics.steps, 80) << "the start no longer shows the problem";
  EXPECT_EQ(gives_up.result.stop_reason, give_up_reason);
  EXPECT_FALSE(gives_up.result.metrics.success);
  const auto squeezes = run_start(planner, true);
  std::printf("%s: %s in %d steps, %lld squeeze plans\n", planner.c_str(),
              squeezes.result.metrics.success ? "success" : "failure", squeezes.result.metrics.steps,
              static_cast<long long>(squeezes.result.counters.at("squeeze_plans")));
  EXPECT_GT(squeezes.result.counters.at("squeeze_plans"), 0);
  EXPECT_TRUE(squeezes.result.metrics.success);
}

TEST(GapSqueezeEpisode, SsrGeometricLeavesTheBedroomThroughTheGap) {
  expect_squeezes_instead_of("ssr_geometric", "exploration complete: no frontier or active region left");
}

TEST(GapSqueezeEpisode, FrontierLeavesTheBedroomThroughTheGap) {
  expect_squeezes_instead_of("frontier", "no reachable exploration target");
}

}  // namespace
}  // namespace ssr::eval
