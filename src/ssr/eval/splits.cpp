// SPDX-License-Identifier: Apache-2.0
#include "ssr/eval/splits.hpp"

#include "ssr/core/error.hpp"

namespace ssr::eval {

// Seed ranges used before the splits existed (docs/benchmark.md §Splits): 700-711 tuning,
// 1001-1060 calibration, 3001-3060, 4001-4060, 5001-5060 and 6001-6060 evaluations. val, test
// and tune_large start far from all of them.
const std::vector<SplitSpec>& named_splits() {
  static const std::vector<SplitSpec> splits{
      {"cal", 1, 1001, 60, "medium", 5, 1007, "calibrating a preset, with random, frontier and oracle only"},
      {"tune", 1, 700, 12, "medium", 5, 700, "tuning planners; anything may run on it any number of times"},
      {"val", 1, 10001, 200, "medium", 5, 10001, "evaluating planner changes, once per change set"},
      {"test", 1, 20001, 400, "medium", 5, 20001, "results that go into the README, run once"},
      // tune's 12 houses resolve only effects of about 20 steps or more; this one is val's size.
      {"tune_large", 1, 30001, 200, "medium", 5, 30001, "tuning planners at val's size (effects of a few steps)"},
  };
  return splits;
}

std::string split_names() {
  std::string names;
  for (const auto& s : named_splits()) names += (names.empty() ? "" : ", ") + s.name;
  return names;
}

const SplitSpec& find_split(const std::string& name) {
  for (const auto& s : named_splits()) {
    if (s.name == name) return s;
  }
  throw Error("--split " + name + ": unknown split (" + split_names() + ")");
}

}  // namespace ssr::eval
