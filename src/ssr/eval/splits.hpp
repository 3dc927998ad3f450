// SPDX-License-Identifier: Apache-2.0
#pragma once
// Named, versioned episode splits (docs/benchmark.md §Splits): each draws its houses from a seed
// range reserved for it and never used for anything else, so a result on `val` or `test` can
// never have been tuned on. `ssrzson episodes --split NAME --preset P` writes one; every episode
// carries "NAME/VERSION" and run.json records it with the file's content hash.
#include <cstdint>
#include <string>
#include <vector>

namespace ssr::eval {

struct SplitSpec {
  std::string name;             ///< cal, tune, val, test, tune_large
  int version = 1;              ///< raised whenever the recipe below changes
  std::uint64_t first_house = 0;  ///< house seeds first_house .. first_house + houses - 1
  int houses = 0;
  std::string house_size;       ///< generator size (small, medium, large)
  int per_scene = 5;            ///< episodes per house
  std::uint64_t episode_seed = 0;  ///< seed for starts, goals and phrasings
  std::string purpose;          ///< what the split may be used for
  /// "NAME/VERSION", as written into every episode.
  std::string tag() const { return name + "/" + std::to_string(version); }
  int episodes() const { return houses * per_scene; }
};

/// Every named split, in the order docs/benchmark.md lists them.
const std::vector<SplitSpec>& named_splits();
/// Their names, comma-separated ("cal, tune, val, test, tune_large"), for help texts and errors.
std::string split_names();
/// The split called `name`. Throws ssr::Error "--split NAME: unknown split (<split_names()>)".
const SplitSpec& find_split(const std::string& name);

}  // namespace ssr::eval
