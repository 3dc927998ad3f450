// SPDX-License-Identifier: Apache-2.0
// The scan's voxel filter: one point per cube, nearest its centre, whatever the order; and what
// it does to a dense scan's integration.
#include "ssr/mapping/voxel_filter.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "ssr/core/random.hpp"
#include "ssr/mapping/occupancy_grid.hpp"

namespace ssr::mapping {
namespace {

TEST(VoxelFilter, KeepsThePointNearestEachCubesCentre) {
  VoxelFilter f;
  // Cube [0, 0.1)^3 has its centre at (0.05, 0.05, 0.05): (0.06, 0.05, 0.05) is 0.01 from it,
  // (0.01, 0.01, 0.01) 0.069. (0.15, ...) is the next cube along x; (-0.01, ...) the one before.
  const std::vector<Vec3> points{{0.01, 0.01, 0.01}, {0.15, 0.05, 0.05}, {0.06, 0.05, 0.05}, {-0.01, 0.05, 0.05}};
  const auto kept = f.filter(points, 0.1);
  ASSERT_EQ(kept.size(), 3u);
  EXPECT_EQ(kept[0], (Vec3{0.06, 0.05, 0.05}));  // in the order the cubes first appear
  EXPECT_EQ(kept[1], (Vec3{0.15, 0.05, 0.05}));
  EXPECT_EQ(kept[2], (Vec3{-0.01, 0.05, 0.05}));
  // Equally near (0.25 either side of the unit cube's centre along z, exact in binary): the
  // smaller by x, y, z.
  const auto tie = f.filter(std::vector<Vec3>{{0.5, 0.5, 0.75}, {0.5, 0.5, 0.25}}, 1.0);
  ASSERT_EQ(tie.size(), 1u);
  EXPECT_EQ(tie[0], (Vec3{0.5, 0.5, 0.25}));
}

TEST(VoxelFilter, NonFiniteAndFarPointsPassThrough) {
  VoxelFilter f;
  const std::vector<Vec3> points{{NAN, 0, 0}, {NAN, 0, 0}, {1e9, 0, 0}, {1e9, 0, 0}, {0.5, 0.5, 0.5}};
  EXPECT_EQ(f.filter(points, 0.05).size(), 5u);  // 21 bits at 5 cm reach 52 km, not 1e9 m
}

TEST(VoxelFilter, ATableThatGrowsKeepsEveryVoxelOnce) {
  // 40 x 40 distinct cubes (the table starts with room for 512), each hit twice, and a NaN among
  // them before and after it grows.
  std::vector<Vec3> points{{NAN, 0, 0}};
  for (int pass = 0; pass < 2; ++pass) {
    for (int i = 0; i < 40; ++i) {
      for (int j = 0; j < 40; ++j) points.push_back({0.1 * i + 0.05, 0.1 * j + 0.05, 0.05 + 0.01 * pass});
    }
    points.push_back({0, NAN, 0});
  }
  VoxelFilter f;
  const auto kept = f.filter(points, 0.1);
  EXPECT_EQ(kept.size(), 1600u + 3u);
  EXPECT_EQ(kept[1], (Vec3{0.05, 0.05, 0.05}));  // the first pass's point is at the centre
  EXPECT_EQ(f.filter(points, 0.1).size(), 1603u);  // and again, on the grown table
}

TEST(VoxelFilter, TheKeptSetDoesNotDependOnOrder) {
  Rng rng(11);
  std::vector<Vec3> points;
  for (int i = 0; i < 3000; ++i) points.push_back({rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(0, 0.5)});
  VoxelFilter f;
  auto sorted = [](std::span<const Vec3> s) {
    std::vector<Vec3> v(s.begin(), s.end());
    std::sort(v.begin(), v.end(), [](const Vec3& a, const Vec3& b) { return std::tie(a.x, a.y, a.z) < std::tie(b.x, b.y, b.z); });
    return v;
  };
  const auto reference = sorted(f.filter(points, 0.1));
  EXPECT_LT(reference.size(), points.size());  // 3000 points in 2 x 2 x 0.5 m: cubes are shared
  for (int seed = 0; seed < 3; ++seed) {
    Rng shuffle(static_cast<std::uint64_t>(seed));
    shuffle.shuffle(points);
    EXPECT_EQ(sorted(f.filter(points, 0.1)), reference);
  }
}

TEST(VoxelFilter, ADenseScanMapsTheSameWallWithAFractionOfTheRays) {
  // A depth-image-like scan: a wall 2 m ahead, 2 m wide, sampled every 5 mm from 0.1 to 0.9 m.
  std::vector<Vec3> wall;
  for (double y = -1.0; y <= 1.0; y += 0.005) {
    for (double z = 0.1; z <= 0.9; z += 0.005) wall.push_back({2.03, y, z});
  }
  OccupancyOptions every, cubes;
  cubes.scan_voxel_size = 0.05;  // the default, 0, casts every point
  OccupancyGrid all(every), filtered(cubes);
  const Vec3 sensor{0.05, 0.05, 0.5};
  const auto a = all.integrate(sensor, wall);
  const auto b = filtered.integrate(sensor, wall);
  EXPECT_EQ(a.rays, wall.size());
  EXPECT_LT(b.rays * 80, wall.size());  // 401 x 161 points, 40 x 16 cubes
  EXPECT_EQ(all.occupied_cell_count(), filtered.occupied_cell_count());
  int differ = 0, free_cells = 0;
  for (int y = -12; y <= 12; ++y) {
    for (int x = -2; x <= 22; ++x) {
      EXPECT_EQ(all.state({x, y}) == CellState::kOccupied, filtered.state({x, y}) == CellState::kOccupied) << x << "," << y;
      free_cells += all.state({x, y}) == CellState::kFree;
      differ += all.state({x, y}) != filtered.state({x, y});
    }
  }
  EXPECT_GT(free_cells, 150);
  EXPECT_LE(differ * 50, free_cells) << differ << " of " << free_cells;  // at most 2 %
}

}  // namespace
}  // namespace ssr::mapping
