// SPDX-License-Identifier: Apache-2.0
#pragma once
// Episodes, a deterministic fake episode runner and settings for harness tests.

#include <filesystem>
#include <string>
#include <vector>

#include "ssr/eval/harness.hpp"
#include "support/test_support.hpp"

namespace ssr::eval {

namespace fs = std::filesystem;

inline fs::path fresh_dir(const std::string& name) { return test_support::absent_scratch_path("harness_test_" + name); }

inline std::vector<Episode> make_episodes(int n) {
  std::vector<Episode> out;
  for (int i = 0; i < n; ++i) {
    Episode e;
    e.id = "ep" + std::to_string(i);
    e.scene = "house.json";
    e.goal_category = i % 2 ? "chair" : "bed";
    e.instruction = "find " + e.goal_category;
    e.geodesic_distance = 2.0 + i;
    e.seed = static_cast<std::uint64_t>(i);
    out.push_back(e);
  }
  return out;
}

// Deterministic fake: success on even seeds, SPL 0.5.
inline EpisodeResult fake_run(const Episode& e, const std::string& planner) {
  EpisodeResult r;
  r.planner = planner;
  r.episode_id = e.id;
  r.scene = e.scene;
  r.goal_category = e.goal_category;
  r.instruction = e.instruction;
  r.parsed_category = e.goal_category;
  r.parse_ok = true;
  r.seed = e.seed;
  r.geodesic_distance = e.geodesic_distance;
  r.metrics.success = e.seed % 2 == 0;
  r.metrics.spl = r.metrics.success ? 0.5 : 0.0;
  r.metrics.dts = r.metrics.success ? 0.0 : 3.0;
  r.metrics.steps = 10;
  r.termination = Termination::kStopped;
  return r;
}

inline RunSettings settings_for(const std::vector<std::string>& planners) {
  RunSettings s;
  s.episodes_hash = "abc";
  s.episode_count = 6;
  s.planners = planners;
  return s;
}

inline HarnessOptions options_for(const fs::path& dir, ShardSpec shard = {}) {
  HarnessOptions o;
  o.out_dir = dir;
  o.jobs = 2;
  o.shard = shard;
  o.show_progress = false;
  return o;
}

}  // namespace ssr::eval
