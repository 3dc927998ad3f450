// SPDX-License-Identifier: Apache-2.0
// What SsrPolicy does with sightings of the target: approach a confirmed one, drive to look again
// at one not yet confirmed, and (context_check) doubt one with nothing related around it.
#include <algorithm>
#include <string>

#include "ssr/planning/ssr/format_point.hpp"
#include "ssr/planning/ssr/ssr_policy.hpp"

namespace ssr::planning::ssr_planner {

std::optional<Command> SsrPolicy::approach(const Vec2& robot) {
  const auto index = goals_.confirmed(robot);
  if (!index) return std::nullopt;
  const Vec2 goal = goals_.clusters()[*index].position;
  if (const auto cell = approach_cell(*grid_, field_, goal, options_.goal)) {
    if (auto path = field_.path_to(*grid_, *cell)) {
      approach_failures_ = 0;
      ++stats_.counters["approach_plans"];
      return follow(std::move(*path), grid_->to_world(*cell),
                    "approach: " + goal_.category + " confirmed at " + fmt_point(goal), "approach");
    }
  }
  if (++approach_failures_ >= options_.goal.give_up_cycles) {
    goals_.cluster(*index).abandoned = true;
    approach_failures_ = 0;
    ++stats_.counters["targets_abandoned"];
  }
  return std::nullopt;
}

// context_check (docs/planner.md §11.2): stopping at a look-alike ends the episode, so a sighting with
// no related object around it must also be seen from close by, where the detector errs least.
// Re-judged every cycle, as the context fills in; without semantics nothing is related.
void SsrPolicy::mark_out_of_place_sightings() {
  for (std::size_t i = 0; i < goals_.clusters().size(); ++i) {
    auto& c = goals_.cluster(i);
    if (!c.abandoned) {
      c.needs_close_look = options_.goal.close_look || sighting_context(c.position) < options_.context_threshold;
    }
  }
}

// The strongest relevance of a non-target semantic point within context_radius of `p`.
double SsrPolicy::sighting_context(const Vec2& p) {
  double strongest = 0;
  semantic_.index().for_each_within(p, options_.context_radius, [&](std::size_t, const SemanticPoint& q, double) {
    if (!goals_.matcher().matches(q.label)) strongest = std::max(strongest, q.relevance);
  });
  return strongest;
}

// A target sighting that is not confirmed yet (seen in fewer than k cycles, e.g. a glimpse through
// a door): drive toward it so the camera looks again. It is checked before exploring when its
// path distance is at most `max_distance`. Reaching it without confirmation abandons it (a false
// detection); with `last_resort` an unreachable one is abandoned too.
std::optional<Command> SsrPolicy::verify_sighting(const Vec2& robot, double max_distance, bool last_resort) {
  if (!options_.verify_sightings) return std::nullopt;
  const auto cand = goals_.candidate();
  if (!cand) return std::nullopt;
  const Vec2 goal = goals_.clusters()[*cand].position;
  const bool arrived = distance(robot, goal) <= options_.goal.reach();
  if (const auto cell = arrived ? std::nullopt : approach_cell(*grid_, field_, goal, options_.goal)) {
    const auto d = field_.distance(*cell);
    if (d && *d > max_distance) return std::nullopt;  // too far to check now
    if (auto path = field_.path_to(*grid_, *cell)) {
      ++stats_.counters["verify_plans"];
      return follow(std::move(*path), grid_->to_world(*cell),
                    "verify: " + goal_.category + " sighted " + std::to_string(goals_.clusters()[*cand].cycles) +
                        "x at " + fmt_point(goal), "verify");
    }
  }
  if (arrived || last_resort) {
    goals_.cluster(*cand).abandoned = true;
    ++stats_.counters["candidates_rejected"];
  }
  return std::nullopt;
}

}  // namespace ssr::planning::ssr_planner
