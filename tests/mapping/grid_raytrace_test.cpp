// SPDX-License-Identifier: Apache-2.0
// The segment walk behind every lidar, coverage and camera ray (mapping/grid_raytrace.hpp), with
// cells and crossing parameters worked out by hand on a 1 m grid.
#include "ssr/mapping/grid_raytrace.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace ssr::mapping {
namespace {

struct Visit {
  CellIndex c;
  double t_enter, t_exit;
};

std::vector<Visit> walk(const Vec2& a, const Vec2& b) {
  std::vector<Visit> out;
  trace_segment(a, b, 1.0, [&](const CellIndex& c, double t0, double t1) {
    out.push_back({c, t0, t1});
    return true;
  });
  return out;
}

TEST(GridRaytrace, AnAxisAlignedSegmentCrossesACellPerMetre) {
  // x from 0.5 to 3.5: cells 0..3, boundaries at x = 1, 2, 3, i.e. t = 1/6, 1/2, 5/6.
  const auto v = walk({0.5, 0.5}, {3.5, 0.5});
  ASSERT_EQ(v.size(), 4u);
  for (int i = 0; i < 4; ++i) EXPECT_EQ(v[static_cast<std::size_t>(i)].c, (CellIndex{i, 0}));
  EXPECT_DOUBLE_EQ(v[0].t_enter, 0.0);
  EXPECT_NEAR(v[0].t_exit, 1.0 / 6, 1e-12);
  EXPECT_NEAR(v[1].t_exit, 0.5, 1e-12);
  EXPECT_NEAR(v[2].t_exit, 5.0 / 6, 1e-12);
  EXPECT_DOUBLE_EQ(v[3].t_exit, 1.0);
  for (std::size_t i = 1; i < v.size(); ++i) EXPECT_EQ(v[i].t_enter, v[i - 1].t_exit);
}

TEST(GridRaytrace, ASlantedSegmentIsFourConnectedAndEndsInTheEndCell) {
  // (0.2, 0.1) -> (2.6, 1.3): slope 1/2; it crosses x = 1 at t = 1/3 (y = 0.5), then passes
  // through the vertex (2, 1) at t = 3/4, where rounding decides which side cell it visits.
  const auto v = walk({0.2, 0.1}, {2.6, 1.3});
  ASSERT_EQ(v.size(), 4u);  // |dx| + |dy| + 1 = 2 + 1 + 1
  EXPECT_EQ(v[0].c, (CellIndex{0, 0}));
  EXPECT_EQ(v[1].c, (CellIndex{1, 0}));
  EXPECT_EQ(v.back().c, (CellIndex{2, 1}));
  for (std::size_t i = 1; i < v.size(); ++i) {
    const int step = std::abs(v[i].c.x - v[i - 1].c.x) + std::abs(v[i].c.y - v[i - 1].c.y);
    EXPECT_EQ(step, 1) << "cell " << i;
  }
  EXPECT_NEAR(v[0].t_exit, 0.8 / 2.4, 1e-12);  // x = 1 at t = (1 - 0.2) / 2.4
}

TEST(GridRaytrace, TheWalkValueCountsItsCellsAndStopsAtTheEnd) {
  SegmentWalk w({-0.5, 0.5}, {0.5, -1.5}, 1.0);  // cells (-1, 0) to (0, -2): 1 + 2 + 1 cells
  EXPECT_EQ(w.cells_left(), 4);
  int visited = 1;
  while (w.advance()) ++visited;
  EXPECT_EQ(visited, 4);
  EXPECT_EQ(w.x, 0);
  EXPECT_EQ(w.y, -2);
  EXPECT_EQ(w.cells_left(), 1);
  EXPECT_DOUBLE_EQ(w.t_exit, 1.0);
  EXPECT_FALSE(w.advance());
}

TEST(GridRaytrace, AVisitThatReturnsFalseStopsTheWalk) {
  int calls = 0;
  const bool finished = trace_segment({0.5, 0.5}, {9.5, 0.5}, 1.0, [&](const CellIndex& c, double, double) {
    ++calls;
    return c.x < 2;
  });
  EXPECT_FALSE(finished);
  EXPECT_EQ(calls, 3);
  EXPECT_TRUE(trace_segment({0.5, 0.5}, {0.7, 0.6}, 1.0, [](const CellIndex&, double, double) { return true; }));
}

}  // namespace
}  // namespace ssr::mapping
