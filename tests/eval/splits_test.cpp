// SPDX-License-Identifier: Apache-2.0
#include "ssr/eval/splits.hpp"

#include <gtest/gtest.h>

#include "ssr/core/error.hpp"
#include "ssr/eval/episode.hpp"

namespace ssr::eval {
namespace {

bool overlaps(std::uint64_t a0, std::uint64_t a1, std::uint64_t b0, std::uint64_t b1) { return a0 <= b1 && b0 <= a1; }

TEST(Splits, HouseRangesAreDisjointFromEachOtherAndFromEveryRangeUsedBefore) {
  // Ranges used before the splits existed (docs/benchmark.md §Splits): calibration and tuning are
  // the cal and tune splits themselves; these evaluation sets must stay out of val and test.
  const std::vector<std::pair<std::uint64_t, std::uint64_t>> evaluated = {
      {3001, 3060}, {4001, 4060}, {5001, 5060}, {6001, 6060}};
  const auto& splits = named_splits();
  for (std::size_t i = 0; i < splits.size(); ++i) {
    const auto& a = splits[i];
    const std::uint64_t a1 = a.first_house + static_cast<std::uint64_t>(a.houses) - 1;
    for (std::size_t j = i + 1; j < splits.size(); ++j) {
      const auto& b = splits[j];
      EXPECT_FALSE(overlaps(a.first_house, a1, b.first_house, b.first_house + b.houses - 1)) << a.name << " " << b.name;
    }
    for (const auto& [lo, hi] : evaluated) EXPECT_FALSE(overlaps(a.first_house, a1, lo, hi)) << a.name << " " << lo;
  }
}

TEST(Splits, ValAndTestAreLargeEnoughToResolveSmallDifferences) {
  EXPECT_GE(find_split("val").houses, 200);
  EXPECT_GE(find_split("val").episodes(), 1000);
  EXPECT_GE(find_split("test").houses, 400);
  EXPECT_GE(find_split("test").episodes(), 2000);
  EXPECT_EQ(find_split("val").tag(), "val/1");
  EXPECT_GE(find_split("tune_large").houses, find_split("val").houses);  // tuning that can resolve val's effects
  try {
    find_split("validation");
    FAIL() << "an unknown split must be refused";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("cal, tune, val, test"), std::string::npos) << e.what();
  }
}

TEST(Splits, AnEpisodeFileNamesItsSplitOnlyWhenEveryEpisodeSharesIt) {
  Episode a, b;
  a.split = b.split = "val/1";
  EXPECT_EQ(episodes_split({a, b}), "val/1");
  b.split = "test/1";
  EXPECT_EQ(episodes_split({a, b}), "mixed");
  EXPECT_EQ(episodes_split({}), "");
  a.id = "e";
  a.scene = "s.json";
  a.goal_category = "chair";
  EXPECT_EQ(episode_from_json_line(episode_to_json_line(a), "t").split, "val/1");
  a.split.clear();
  EXPECT_EQ(episode_to_json_line(a).find("split"), std::string::npos);  // ad-hoc files unchanged
}

}  // namespace
}  // namespace ssr::eval
