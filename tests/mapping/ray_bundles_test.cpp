// SPDX-License-Identifier: Apache-2.0
// Rays grouped by their 2D direction, and the clearing pass that walks each group's line once.
#include "ssr/mapping/ray_bundles.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "ssr/mapping/occupancy_grid.hpp"

namespace ssr::mapping {
namespace {

std::vector<std::uint32_t> rays_of(RayBundles& b, std::size_t k) {
  const auto r = b.rays(k);
  return {r.begin(), r.end()};
}

TEST(RayBundles, RaysAlongOneDirectionShareABundleAndOthersDoNot) {
  const double a = 1e-6;  // a thousand quanta of 2^-30 away from (1, 0)
  const std::vector<Vec2> directions{{1, 0}, {0.6, 0.8}, {1, 0}, {0, 0}, {std::cos(a), std::sin(a)}, {0.6, 0.8}, {0, 0}};
  RayBundles b;
  b.group(directions);
  ASSERT_EQ(b.size(), 4u);  // in the order of first appearance, each bundle's rays ascending
  EXPECT_EQ(rays_of(b, 0), (std::vector<std::uint32_t>{0, 2}));
  EXPECT_EQ(rays_of(b, 1), (std::vector<std::uint32_t>{1, 5}));
  EXPECT_EQ(rays_of(b, 2), (std::vector<std::uint32_t>{3, 6}));  // no horizontal extent
  EXPECT_EQ(rays_of(b, 3), (std::vector<std::uint32_t>{4}));
  b.group(std::vector<Vec2>{{0, 1}});  // a new grouping replaces the last
  ASSERT_EQ(b.size(), 1u);
  EXPECT_EQ(rays_of(b, 0), (std::vector<std::uint32_t>{0}));
}

TEST(RayBundles, ATableThatGrowsKeepsEveryDirectionOnce) {
  std::vector<Vec2> directions;
  for (int i = 0; i < 6000; ++i) {
    const double a = 2 * M_PI * (i % 3000) / 3000;  // each direction twice
    directions.push_back({std::cos(a), std::sin(a)});
  }
  RayBundles b;
  b.group(directions);
  ASSERT_EQ(b.size(), 3000u);
  for (std::size_t k = 0; k < b.size(); ++k) {
    const auto r = rays_of(b, k);
    ASSERT_EQ(r.size(), 2u);
    EXPECT_EQ(r[1], r[0] + 3000);
  }
}

// A level lidar in a 6 x 5 m room (walls off the cell edges, where a ray turned by 1e-9 could land
// in the next cell) with a table top 0.7-0.75 m high over [2, 3] x [1.5, 2.5]: the
// first return of each ray (floor, walls, the table's top or its underside).
std::vector<Vec3> room_scan(const Vec3& o, int columns, int channels, double spin) {
  std::vector<Vec3> points;
  for (int ch = 0; ch < channels; ++ch) {
    const double e = (-25.0 + 50.0 * ch / (channels - 1)) * M_PI / 180;
    for (int col = 0; col < columns; ++col) {
      const double a = 2 * M_PI * col / columns + spin * (ch + 1);
      const Vec3 d{std::cos(e) * std::cos(a), std::cos(e) * std::sin(a), std::sin(e)};
      double t = std::numeric_limits<double>::infinity();
      auto nearer = [&](double s, bool inside) {
        if (s > 0 && inside) t = std::min(t, s);
      };
      for (const double wall : {0.033, 6.017}) nearer((wall - o.x) / d.x, true);
      for (const double wall : {0.041, 5.029}) nearer((wall - o.y) / d.y, true);
      nearer(-o.z / d.z, true);  // the floor
      for (const double top : {0.7, 0.75}) {
        const double s = (top - o.z) / d.z;
        const Vec3 p = o + d * s;
        nearer(s, p.x >= 2 && p.x <= 3 && p.y >= 1.5 && p.y <= 2.5);
      }
      points.push_back(o + d * t);
    }
  }
  return points;
}

TEST(OccupancyScan, RaysSharingADirectionClearAsIfEachWereWalkedAlone) {
  // The same scans twice: as a level lidar gives them (each column's rays share one 2D line) and
  // with channel k turned by k times 3e-9 rad, three quanta of the bundles' key (every ray its own
  // line; the cells the same unless a ray passes within 3e-7 m of a cell corner).
  OccupancyGrid bundled, alone;
  int scans = 0;
  for (const Vec3& origin : {Vec3{1.234, 2.345, 0.5}, Vec3{4.321, 3.123, 0.5}, Vec3{2.517, 0.813, 0.5},
                             Vec3{1.234, 2.345, 0.5}, Vec3{3.377, 4.019, 0.5}}) {
    const ScanUpdateStats a = bundled.integrate(origin, room_scan(origin, 90, 16, 0.0));
    const ScanUpdateStats b = alone.integrate(origin, room_scan(origin, 90, 16, 3e-9));
    EXPECT_EQ(a.lines, 90u);
    EXPECT_EQ(b.lines, 90u * 16u);
    EXPECT_EQ(a.cells_changed, b.cells_changed) << "scan " << scans;
    ++scans;
  }
  ASSERT_EQ(bundled.min_index(), alone.min_index());
  ASSERT_EQ(bundled.max_index(), alone.max_index());
  int occupied = 0, free = 0;
  for (int y = bundled.min_index().y; y <= bundled.max_index().y; ++y) {
    for (int x = bundled.min_index().x; x <= bundled.max_index().x; ++x) {
      ASSERT_EQ(bundled.state({x, y}), alone.state({x, y})) << x << "," << y;
      occupied += bundled.state({x, y}) == CellState::kOccupied;
      free += bundled.state({x, y}) == CellState::kFree;
    }
  }
  EXPECT_EQ(bundled.revision(), alone.revision());
  EXPECT_GT(occupied, 150);  // walls and the table's edges are in the map, the room mostly free
  EXPECT_GT(free, 1500);
}

}  // namespace
}  // namespace ssr::mapping
