// SPDX-License-Identifier: Apache-2.0
// Which planners are bounds, and how tables and plots name them (eval/bounds.hpp).
#include "ssr/eval/bounds.hpp"

#include <gtest/gtest.h>

namespace ssr::eval {
namespace {

TEST(Bounds, TheOraclesAndTheirVariantsAreBoundsNamedByWhatTheyKnow) {
  EXPECT_EQ(bound_label("oracle"), "oracle (upper bound)");
  EXPECT_EQ(bound_label("room_oracle"), "room_oracle (bound: true rooms)");
  EXPECT_EQ(bound_label("room_oracle+lambda2=0"), "room_oracle+lambda2=0 (bound: true rooms)");
  EXPECT_EQ(bound_label("room_oracle_seen"), "room_oracle_seen (bound: true rooms where seen)");
  EXPECT_EQ(bound_label("room_oracle_seen+lambda2=0.5"), "room_oracle_seen+lambda2=0.5 (bound: true rooms where seen)");
  EXPECT_EQ(bound_label("room_oracle_seen_next_door"), "room_oracle_seen_next_door (bound: true rooms where seen, layout next door)");
  // Names that only begin like a bound are planners.
  for (const char* planner : {"ssr", "oracles", "room_oracle_seenx", "room_oraclex", "frontier+oracle"}) {
    EXPECT_FALSE(is_bound(planner)) << planner;
    EXPECT_EQ(bound_label(planner), planner);
  }
}

}  // namespace
}  // namespace ssr::eval
