// SPDX-License-Identifier: Apache-2.0
#include "ssr/sim/lidar.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <vector>

#include "sensor_scenes.hpp"
#include "ssr/core/error.hpp"

namespace ssr::sim {
namespace {

using test::kDeg;
using test::kTol;
constexpr double kInner = 0.05;  // half the wall thickness: inner faces at 0.05 and 3.95

// Rows every 1 deg from -7 to 52 (60 rows), columns every 1 deg.
LidarOptions one_degree_pattern() {
  LidarOptions o;
  o.channels = 60;
  o.horizontal_resolution_deg = 1.0;
  return o;
}

// Range along a ray of elevation `el` in a room seen from height h, wall at horizontal distance w.
double analytic_range(double w, double el, double h) {
  const double to_wall = w / std::cos(el);
  if (el > 0) return std::min(to_wall, (test::kWallHeight - h) / std::sin(el));
  if (el < 0) return std::min(to_wall, h / std::sin(-el));
  return to_wall;
}

TEST(Lidar, SquareRoomPointsStayInsideAndMatchHandDistances) {
  const RayCaster caster(test::square_room());
  Lidar lidar(one_degree_pattern(), 1);
  const Pose2 pose{2.0, 2.0, 0.3};
  const Vec3 o = lidar.origin(pose);
  EXPECT_NEAR(o.z, 0.5, 1e-12);
  const PointCloud points = lidar.scan(caster, pose);
  ASSERT_EQ(points.size(), lidar.ray_count());  // a closed room returns every ray
  EXPECT_EQ(lidar.ray_count(), 60u * 360u);
  double nearest = 1e9;
  double farthest = 0.0;
  for (const Vec3& p : points) {
    EXPECT_GE(p.x, kInner - kTol);
    EXPECT_LE(p.x, 4.0 - kInner + kTol);
    EXPECT_GE(p.y, kInner - kTol);
    EXPECT_LE(p.y, 4.0 - kInner + kTol);
    EXPECT_GE(p.z, -kTol);
    EXPECT_LE(p.z, test::kWallHeight + kTol);
    const double r = (p - o).norm();
    nearest = std::min(nearest, r);
    farthest = std::max(farthest, r);
  }
  // Hand computation: nearest is the horizontal row straight at a wall (1.95 m); farthest is the
  // best row towards a corner. Yaw 0.3 rad is not a whole degree, so columns miss the exact axes.
  double expect_near = 1e9;
  double expect_far = 0.0;
  for (int col = 0; col < 360; ++col) {
    const double az = pose.yaw + col * kDeg;
    const double c = std::cos(az);
    const double s = std::sin(az);
    const double tx = c > 0 ? (3.95 - 2.0) / c : (c < 0 ? (kInner - 2.0) / c : 1e9);
    const double ty = s > 0 ? (3.95 - 2.0) / s : (s < 0 ? (kInner - 2.0) / s : 1e9);
    const double w = std::min(tx, ty);
    for (int row = -7; row <= 52; ++row) {
      const double r = analytic_range(w, row * kDeg, 0.5);
      expect_near = std::min(expect_near, r);
      expect_far = std::max(expect_far, r);
    }
  }
  EXPECT_NEAR(nearest, expect_near, kTol);
  EXPECT_NEAR(farthest, expect_far, kTol);
  EXPECT_LT(expect_near, 1.96);
  EXPECT_GT(expect_far, 3.3);  // near the top corner: sqrt(2 * 1.95^2 + 2.1^2) = 3.466
}

// The scan casts its rays in tiles (faster); the points must be exactly those of a row-major cast,
// in row-major order. 7 rows x 90 columns leave partial tiles at both edges.
TEST(Lidar, TiledCastGivesTheRowMajorPoints) {
  Scene room = test::square_room();
  room.objects.push_back(test::box("o0", "sofa", {1.0, 1.0, 0.4}, {0.8, 1.6, 0.8}, 0.3));
  const RayCaster caster(room);
  LidarOptions opt;
  opt.channels = 7;
  opt.horizontal_resolution_deg = 4.0;
  Lidar lidar(opt, 1);
  const Pose2 pose{2.2, 1.7, 0.4};
  const PointCloud points = lidar.scan(caster, pose);
  const Vec3 o = lidar.origin(pose);
  std::vector<Ray> rays;
  for (const Vec3& d : lidar.sensor_directions()) {
    rays.push_back(Ray{o, {std::cos(pose.yaw) * d.x - std::sin(pose.yaw) * d.y,
                           std::sin(pose.yaw) * d.x + std::cos(pose.yaw) * d.y, d.z},
                       opt.max_range});
  }
  std::vector<RayHit> hits;
  caster.cast_batch(rays, hits);
  PointCloud expected;
  for (const RayHit& h : hits) {
    if (h.instance != kNoHit && h.distance >= opt.min_range) expected.push_back(h.point);
  }
  ASSERT_EQ(points.size(), expected.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    EXPECT_EQ(points[i].x, expected[i].x) << i;
    EXPECT_EQ(points[i].y, expected[i].y) << i;
    EXPECT_EQ(points[i].z, expected[i].z) << i;
  }
}

TEST(Lidar, TiledCastSlotsArePermutation) {
  // 3 x 5 grid, tiles of 2: tile (0,0) = rays 0,1,5,6; tile (0,1) = 2,3,7,8; tile (0,2) = 4,9; ...
  const std::vector<std::uint32_t> slot = tiled_cast_slots(3, 5, 2);
  const std::vector<std::uint32_t> want{0, 1, 4, 5, 8, 2, 3, 6, 7, 9, 10, 11, 12, 13, 14};
  EXPECT_EQ(slot, want);
  std::vector<std::uint32_t> big = tiled_cast_slots(32, 360);
  std::sort(big.begin(), big.end());
  for (std::size_t i = 0; i < big.size(); ++i) ASSERT_EQ(big[i], i);
  EXPECT_THROW(tiled_cast_slots(2, 2, 0), Error);
}

TEST(Lidar, VerticalAnglesRespected) {
  const RayCaster caster(test::square_room());
  LidarOptions opt;  // defaults: 32 rows from -7 to 52 deg
  Lidar lidar(opt, 1);
  const Pose2 pose{1.3, 2.6, -0.7};
  const Vec3 o = lidar.origin(pose);
  const PointCloud points = lidar.scan(caster, pose);
  std::set<long> rows;
  for (const Vec3& p : points) {
    const Vec3 d = p - o;
    const double el = std::atan2(d.z, std::hypot(d.x, d.y)) / kDeg;
    EXPECT_GE(el, -7.0 - 1e-3);
    EXPECT_LE(el, 52.0 + 1e-3);
    // Every elevation is one of the 32 evenly spaced rows.
    const double row = (el + 7.0) / (59.0 / 31.0);
    EXPECT_NEAR(row, std::round(row), 1e-3);
    rows.insert(std::lround(row));
  }
  EXPECT_EQ(rows.size(), 32u);
  EXPECT_EQ(*rows.begin(), 0);
  EXPECT_EQ(*rows.rbegin(), 31);
}

TEST(Lidar, MountOffsetAndMinRange) {
  LidarOptions opt = one_degree_pattern();
  opt.mount_forward = 0.2;
  opt.mount_height = 0.45;
  Lidar lidar(opt, 1);
  const Vec3 o = lidar.origin({1.0, 1.0, M_PI / 2});
  EXPECT_NEAR(o.x, 1.0, 1e-12);
  EXPECT_NEAR(o.y, 1.2, 1e-12);
  EXPECT_NEAR(o.z, 0.45, 1e-12);
  // Sensor 0.08 m from the inner wall face: the rays straight at it fall in the 0.1 m blind zone.
  const RayCaster caster(test::square_room());
  const Pose2 pose{kInner + 0.08 - 0.2, 2.0, 0.0};  // origin at x = 0.13, facing +x
  const PointCloud points = lidar.scan(caster, Pose2{pose.x, pose.y, 0.0});
  EXPECT_LT(points.size(), lidar.ray_count());
  for (const Vec3& p : points) EXPECT_GE((p - lidar.origin(pose)).norm(), opt.min_range - kTol);
}

TEST(Lidar, RangeNoiseHasConfiguredMeanAndStddev) {
  const RayCaster caster(test::square_room());
  LidarOptions exact_opt = one_degree_pattern();
  LidarOptions noisy_opt = exact_opt;
  noisy_opt.range_noise_stddev = 0.03;
  Lidar exact(exact_opt, 5);
  Lidar noisy(noisy_opt, 5);
  const Pose2 pose{1.7, 2.2, 0.1};
  const Vec3 o = exact.origin(pose);
  const PointCloud a = exact.scan(caster, pose);
  const PointCloud b = noisy.scan(caster, pose);
  ASSERT_EQ(a.size(), b.size());  // every range is far from the limits: no ray lost to noise
  double sum = 0.0;
  double sum_sq = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const double e = (b[i] - o).norm() - (a[i] - o).norm();
    sum += e;
    sum_sq += e * e;
  }
  const double n = static_cast<double>(a.size());
  const double mean = sum / n;
  const double stddev = std::sqrt(sum_sq / n - mean * mean);
  EXPECT_LT(std::abs(mean), 4.0 * 0.03 / std::sqrt(n));
  EXPECT_NEAR(stddev, 0.03, 0.03 * 0.03);
}

TEST(Lidar, DeterministicPerSeedAndCallOrder) {
  const RayCaster caster(test::square_room());
  LidarOptions opt;
  opt.range_noise_stddev = 0.02;
  opt.dropout_probability = 0.1;
  Lidar a(opt, 42);
  Lidar b(opt, 42);
  Lidar c(opt, 43);
  const Pose2 pose{2.0, 1.5, 1.0};
  const PointCloud a1 = a.scan(caster, pose);
  const PointCloud a2 = a.scan(caster, pose);
  EXPECT_EQ(a1, b.scan(caster, pose));
  EXPECT_EQ(a2, b.scan(caster, pose));
  EXPECT_NE(a1, a2);  // the noise stream advances
  EXPECT_NE(a1, c.scan(caster, pose));
}

TEST(Lidar, DropoutRemovesTheConfiguredFraction) {
  const RayCaster caster(test::square_room());
  LidarOptions opt = one_degree_pattern();
  opt.dropout_probability = 0.3;
  Lidar lidar(opt, 9);
  const double kept = static_cast<double>(lidar.scan(caster, {2, 2, 0}).size()) / lidar.ray_count();
  EXPECT_NEAR(kept, 0.7, 0.015);  // 21600 rays: stddev of the fraction is 0.003
}

TEST(Lidar, RotatingPatternFillsTheGapsBetweenColumns) {
  const RayCaster caster(test::square_room());
  LidarOptions opt;
  opt.channels = 1;
  opt.vertical_min_deg = opt.vertical_max_deg = 0.0;
  opt.horizontal_resolution_deg = 10.0;
  auto azimuths = [&](Lidar& lidar) {
    std::vector<double> out;
    const Vec3 o = lidar.origin({2, 2, 0});
    for (const Vec3& p : lidar.scan(caster, {2, 2, 0})) {
      double az = std::atan2(p.y - o.y, p.x - o.x) / kDeg;
      out.push_back(az < -1e-9 ? az + 360.0 : az);
    }
    std::sort(out.begin(), out.end());
    return out;
  };
  Lidar fixed(opt, 1);
  EXPECT_EQ(azimuths(fixed), azimuths(fixed));
  opt.rotate_pattern = true;
  Lidar rotating(opt, 1);
  const auto first = azimuths(rotating);
  const auto second = azimuths(rotating);
  ASSERT_EQ(first.size(), 36u);
  ASSERT_EQ(second.size(), 36u);
  EXPECT_NEAR(first[0], 0.0, 1e-6);                   // scan 0: no offset
  EXPECT_NEAR(second[0], 10.0 * 0.6180339887, 1e-6);  // scan 1: golden fraction of a column
  EXPECT_NEAR(rotating.next_pattern_offset() / kDeg, 10.0 * 0.2360679775, 1e-6);  // 2 * 0.618 mod 1
}

TEST(Lidar, OptionsValidationAndYaml) {
  EXPECT_TRUE(LidarOptions{}.is_valid(nullptr));
  LidarOptions bad;
  bad.channels = 0;
  std::string error;
  EXPECT_FALSE(bad.is_valid(&error));
  EXPECT_NE(error.find("channels"), std::string::npos);
  EXPECT_THROW(Lidar(bad, 1), Error);
  bad = LidarOptions{};
  bad.max_range = 0.05;
  EXPECT_FALSE(bad.is_valid(nullptr));

  const auto yaml = load_yaml_text("channels: 16\nmax_range: 20.5\n", "lidar.yaml");
  const LidarOptions read = read_lidar_options(ConfigReader(yaml, "lidar.yaml"));
  EXPECT_EQ(read.channels, 16);
  EXPECT_DOUBLE_EQ(read.max_range, 20.5);
  EXPECT_THROW(
      read_lidar_options(ConfigReader(load_yaml_text("chanels: 16\n", "l.yaml"), "l.yaml")), Error);
  try {
    read_lidar_options(
        ConfigReader(load_yaml_text("dropout_probability: 1.5\n", "l.yaml"), "l.yaml"));
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("l.yaml: dropout_probability"), std::string::npos)
        << e.what();
  }
}

// Channels and resolution are bounded together: 4096 x 36000 rays per scan allocated 3.5 GB of
// directions (std::bad_alloc, exit 3) before a single step.
TEST(Lidar, RaysPerScanAreBounded) {
  LidarOptions o;
  o.channels = 4096;
  o.horizontal_resolution_deg = 1.40625;  // 256 columns: exactly 2^20 rays
  EXPECT_TRUE(o.is_valid(nullptr));
  o.horizontal_resolution_deg = 1.0;
  std::string error;
  EXPECT_FALSE(o.is_valid(&error));
  EXPECT_EQ(error, "channels x 360 / horizontal_resolution_deg: at most 1048576 rays per scan, got 1474560");
  o.channels = 32;
  o.horizontal_resolution_deg = 0.01;
  EXPECT_FALSE(o.is_valid(nullptr));
}

}  // namespace
}  // namespace ssr::sim
