// SPDX-License-Identifier: Apache-2.0
// The fan walks from a cell centre (mapping/centred_walks.hpp): the same cells and entry distances
// as SegmentWalk from any cell centre in range, and ties found where rounding would decide.
#include "ssr/mapping/centred_walks.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "ssr/core/random.hpp"
#include "ssr/mapping/grid_raytrace.hpp"

namespace ssr::mapping {
namespace {

constexpr double kResolution = 0.1;
constexpr double kRange = 4.0;
constexpr double kDepth = 1.0;

// The S_cov fan of the ssr preset: 120 rays of 4 m.
std::vector<Vec2> fan(int rays) {
  std::vector<Vec2> reach;
  for (int k = 0; k < rays; ++k) {
    const double a = 2.0 * M_PI * k / rays;
    reach.push_back(Vec2{std::cos(a), std::sin(a)} * kRange);
  }
  return reach;
}

// Whether any of ray k's cells has a gap tie.
bool has_gap_tie(const CentredWalks& walks, std::size_t k) {
  for (std::size_t i = 0; i < walks.cells(k).size(); ++i) {
    if (walks.gap_tie(k, i) != -1) return true;
  }
  return false;
}

TEST(CentredWalks, TiesAreFoundWhereTheyAreAndNowhereElse) {
  const auto reach = fan(120);
  const double gaps[] = {kDepth};
  const CentredWalks walks(reach, kResolution, kRange, gaps);
  ASSERT_EQ(walks.rays(), 120u);
  // Rays 15, 45, 75, 105 run at 45 degrees through every corner on their way.
  std::vector<std::size_t> unwalkable, tied;
  for (std::size_t k = 0; k < walks.rays(); ++k) {
    if (!walks.walkable(k)) unwalkable.push_back(k);
    if (has_gap_tie(walks, k)) tied.push_back(k);
  }
  EXPECT_EQ(unwalkable, (std::vector<std::size_t>{15, 45, 75, 105}));
  // The rays along an axis (0, 30, 60, 90) enter a cell every 0.1 m, those at 30 degrees to one
  // (10, 20, 40, ...) cross a row or column every 0.2 m: for both, two entries lie exactly 1.0 m
  // apart.
  EXPECT_EQ(tied, (std::vector<std::size_t>{0, 10, 20, 30, 40, 50, 60, 70, 80, 90, 100, 110}));
  // A ray along x over 4 m from a cell centre: 41 cells, entered at 0, 0.05, 0.15, ... metres;
  // cell 1 (0.05 m) and cell 11 (1.05 m) are the gap apart, and so on.
  const auto axis = walks.cells(0);
  ASSERT_EQ(axis.size(), 41u);
  EXPECT_EQ(axis[0].dx, 0);
  EXPECT_EQ(axis[0].along, 0.0);
  EXPECT_NEAR(axis[1].along, 0.05, 1e-12);
  EXPECT_NEAR(axis[40].along, 3.95, 1e-12);
  EXPECT_EQ(axis[40].dx, 40);
  EXPECT_EQ(axis[40].dy, 0);
  EXPECT_EQ(walks.gap_tie(0, 0), -1);  // 1.0 m from the start lies inside cell 10, not at an entry
  EXPECT_EQ(walks.gap_tie(0, 1), 11);
  EXPECT_EQ(walks.gap_tie(0, 30), 40);
  EXPECT_EQ(walks.gap_tie(0, 31), -1);
  // Without a gap nothing but the corners ties.
  const CentredWalks no_gaps(reach, kResolution, kRange, {});
  EXPECT_TRUE(no_gaps.walkable(0));
  EXPECT_FALSE(no_gaps.walkable(15));
  for (std::size_t k = 0; k < no_gaps.rays(); ++k) EXPECT_FALSE(has_gap_tie(no_gaps, k)) << k;
}

TEST(CentredWalks, WalkableRaysWalkAsSegmentWalkFromAnyCellCentreInRange) {
  const auto reach = fan(120);
  const double gaps[] = {kDepth};
  const CentredWalks walks(reach, kResolution, kRange, gaps);
  Rng rng(11);
  int starts = 0;
  while (starts < 400) {
    // Small, large and negative cell indices, up to the usable limit.
    const int limit = starts % 4 == 0 ? 100 : starts % 4 == 1 ? 5000 : (1 << 20) - 1;
    const CellIndex c{rng.range(-limit, limit), rng.range(-limit, limit)};
    ASSERT_TRUE(CentredWalks::usable(c));
    ++starts;
    const Vec2 v{(c.x + 0.5) * kResolution, (c.y + 0.5) * kResolution};
    for (std::size_t k = 0; k < walks.rays(); ++k) {
      if (!walks.walkable(k)) continue;
      const auto cells = walks.cells(k);
      std::size_t i = 0;
      std::vector<double> along;
      for (SegmentWalk w(v, v + reach[k], kResolution);; ++i) {
        ASSERT_LT(i, cells.size()) << "start " << c.x << "," << c.y << " ray " << k;
        ASSERT_EQ(w.x - c.x, cells[i].dx) << "ray " << k << " cell " << i;
        ASSERT_EQ(w.y - c.y, cells[i].dy) << "ray " << k << " cell " << i;
        along.push_back(w.t_enter * kRange);
        EXPECT_NEAR(along.back(), cells[i].along, 1e-8);
        if (!w.advance()) break;
      }
      ASSERT_EQ(i + 1, cells.size());
      // Every comparison with the gap that is not a named tie comes out the same.
      for (std::size_t s = 0; s < along.size(); ++s) {
        for (std::size_t n = s + 1; n < along.size(); ++n) {
          if (walks.gap_tie(k, s) == static_cast<int>(n)) continue;
          ASSERT_EQ(along[n] - along[s] > kDepth, cells[n].along - cells[s].along > kDepth)
              << "start " << c.x << "," << c.y << " ray " << k << " cells " << s << ", " << n;
        }
      }
    }
  }
}

TEST(CentredWalks, FarCellsAreNotUsable) {
  EXPECT_TRUE(CentredWalks::usable({(1 << 20) - 1, -(1 << 20) + 1}));
  EXPECT_FALSE(CentredWalks::usable({1 << 20, 0}));
  EXPECT_FALSE(CentredWalks::usable({0, -(1 << 20)}));
}

}  // namespace
}  // namespace ssr::mapping
