// SPDX-License-Identifier: Apache-2.0
// The stop decision's likelihoods are the planner's own: a detector with another confusion table
// and phantom list changes what the robot sees, never the planner's configuration.
#include <gtest/gtest.h>

#include "ssr/eval/preset.hpp"
#include "ssr/eval/runner.hpp"
#include "ssr/planning/ssr/ssr_policy.hpp"
#include "ssr/sim/house_generator.hpp"
#include "two_rooms_episode.hpp"

namespace ssr::eval {
namespace {

std::vector<double> numbers(const planning::StopOptions& o) {
  const auto& e = o.evidence;
  const auto& g = o.goal;
  return {g.success_distance, g.stop_margin, g.confidence_threshold, g.merge_radius, double(g.give_up_cycles),
          g.close_look_distance, e.prior_log_odds, e.hit_log_odds, e.other_log_odds, e.look_alike_log_odds,
          e.miss_log_odds, e.other_label_radius, e.near_distance, e.far_weight, e.small_pixels, e.large_pixels,
          e.small_weight, e.frame_pixels, e.truncation_share, double(e.direction_bins), e.bin_cap, e.confusion_weight, e.context_weight,
          e.context_neutral, e.context_radius, o.confirm_belief, o.reject_belief, o.reconsider_margin,
          double(o.verify_sightings), o.verify_distance, double(o.verify_views), double(o.verify_timeout_cycles),
          double(o.budget_reserve_cycles), o.budget_min_belief, o.rejected_min_belief, double(o.stuck_cycles), o.stuck_distance,
          double(o.look_around_turns)};
}

// The planner as the runner makes it for these run options (PolicyContext from the preset).
planning::StopOptions planner_stop_options(const RunOptions& options) {
  planning::PolicyContext context{Overrides{}.planner_config("ssr"), reasoning::make_reasoner(), 1,
                                  sensor_description(options), {options.max_steps, 0}};
  const auto policy = planning::ssr_planner::make_ssr_policy(context);
  const auto* ssr = dynamic_cast<const planning::ssr_planner::SsrPolicy*>(policy.get());
  EXPECT_NE(ssr, nullptr);
  return ssr ? ssr->options().stop : planning::StopOptions{};
}

TEST(StopDecisionIndependence, AnotherDetectorErrorModelLeavesThePlannersLikelihoodsAlone) {
  const auto frozen = preset_run_options(load_preset("habitat"), {});
  auto other = frozen;
  other.detector.confusions = {{"stool", "chair", 0.9}, {"picture", "tv_monitor", 0.7}, {"chair", "sofa", 0.5}};
  other.detector.phantoms = {{"cabinet", "chair", 0.8}, {"rug", "bed", 0.6}};
  other.detector.false_positives_per_frame = 0.3;
  ASSERT_NE(frozen.detector.confusions.size(), other.detector.confusions.size());

  const auto a = numbers(planner_stop_options(frozen));
  const auto b = numbers(planner_stop_options(other));
  EXPECT_EQ(a, b);
  EXPECT_EQ(a, numbers(planning::StopOptions{}));  // the planner's defaults, nothing else

  // Both worlds run, and what the robot sees differs: the detector is the simulator's alone.
  static auto reasoner = reasoning::make_reasoner();
  const auto episode = test_episodes::kitchen_to_sofa("find the sofa");
  auto run = [&](RunOptions o) {
    o.max_steps = 60;
    o.record_steps = true;
    return run_episode(test_episodes::two_rooms(), episode, PlannerSpec{"ssr", {}, reasoner, "ssr"}, o);
  };
  const auto ra = run(frozen);
  const auto rb = run(other);
  int da = 0, db = 0;
  for (const auto& s : ra.steps) da += s.detections;
  for (const auto& s : rb.steps) db += s.detections;
  EXPECT_NE(da, db);
}

}  // namespace
}  // namespace ssr::eval
