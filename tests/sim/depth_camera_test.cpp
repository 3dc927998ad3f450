// SPDX-License-Identifier: Apache-2.0
#include "ssr/sim/depth_camera.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "sensor_scenes.hpp"
#include "ssr/core/error.hpp"

namespace ssr::sim {
namespace {

using test::kDeg;
using test::kTol;

double angle_between(const Vec3& a, const Vec3& b) {
  return std::acos(std::clamp(a.dot(b), -1.0, 1.0));
}

TEST(DepthCamera, FieldOfViewAtImageEdges) {
  DepthCamera cam(DepthCameraOptions{}, 1);
  const auto& o = cam.options();
  const Vec3 axis{1, 0, 0};
  EXPECT_NEAR(angle_between(cam.camera_direction(0.0, o.height / 2.0), axis), 43.5 * kDeg, 1e-9);
  EXPECT_NEAR(angle_between(cam.camera_direction(o.width, o.height / 2.0), axis), 43.5 * kDeg,
              1e-9);
  EXPECT_NEAR(angle_between(cam.camera_direction(o.width / 2.0, 0.0), axis), 29.0 * kDeg, 1e-9);
  EXPECT_NEAR(angle_between(cam.camera_direction(o.width / 2.0, o.height), axis), 29.0 * kDeg,
              1e-9);
  // u grows to the right (-y in the camera frame), v grows downwards (-z).
  EXPECT_LT(cam.camera_direction(o.width, o.height / 2.0).y, 0.0);
  EXPECT_LT(cam.camera_direction(o.width / 2.0, o.height).z, 0.0);
  // Yaw and pitch: optical axis of a camera pitched up 10 deg, robot facing +y.
  DepthCameraOptions pitched;
  pitched.pitch_deg = 10.0;
  DepthCamera up(pitched, 1);
  const Vec3 d = up.world_direction({0, 0, M_PI / 2}, pitched.width / 2.0, pitched.height / 2.0);
  EXPECT_NEAR(d.x, 0.0, 1e-9);
  EXPECT_NEAR(d.y, std::cos(10 * kDeg), 1e-9);
  EXPECT_NEAR(d.z, std::sin(10 * kDeg), 1e-9);
}

TEST(DepthCamera, FlatWallHasConstantAxialDepth) {
  const RayCaster caster(test::square_room());
  DepthCamera cam(DepthCameraOptions{}, 1);
  const DepthImage img = cam.capture(caster, {2.0, 2.0, 0.0});
  ASSERT_EQ(img.width, 160);
  ASSERT_EQ(img.height, 120);
  int wall = 0;
  int floor = 0;
  for (int v = 0; v < img.height; ++v) {
    for (int u = 0; u < img.width; ++u) {
      const std::size_t i = img.index(u, v);
      ASSERT_TRUE(img.valid(u, v));  // closed room within 10 m: every pixel returns
      if (img.instance[i] == kWallInstance) {
        // The front wall is perpendicular to the optical axis: depth is 1.95 m everywhere on it.
        EXPECT_NEAR(img.depth[i], 1.95, kTol) << u << "," << v;
        EXPECT_NEAR(img.points_world[i].x, 3.95, kTol);
        ++wall;
      } else {
        EXPECT_EQ(img.instance[i], kFloorInstance) << u << "," << v;
        EXPECT_NEAR(img.points_world[i].z, 0.0, kTol);
        EXPECT_GT(v, img.height / 2);  // the floor is only below the horizon
        ++floor;
      }
    }
  }
  // The floor line on the wall is 0.4 m below the camera at 1.95 m: v = h/2 + fy * 0.4 / 1.95.
  const double v_floor = 60.0 + cam.focal_y() * 0.4 / 1.95;
  EXPECT_NEAR(static_cast<double>(floor) / img.width, 120.0 - v_floor, 1.0);
  EXPECT_GT(wall, 0);
}

TEST(DepthCamera, ObjectInFrontGetsItsInstanceAndDepth) {
  Scene s = test::square_room();
  s.objects.push_back(test::box("o0", "chair", {3.0, 1.0, 0.45}, {0.5, 0.5, 0.9}));
  s.objects.push_back(test::box("o1", "plant", {3.0, 2.0, 0.4}, {0.4, 0.4, 0.8}));
  const RayCaster caster(s);
  DepthCamera cam(DepthCameraOptions{}, 1);
  const DepthImage img = cam.capture(caster, {1.0, 2.0, 0.0});
  // Centre pixels look straight at the plant's -x face at x = 2.8: depth 1.8.
  const int cu = img.width / 2;
  const int cv = img.height / 2;
  EXPECT_EQ(img.instance[img.index(cu, cv)], 1);
  EXPECT_NEAR(img.depth[img.index(cu, cv)], 1.8, kTol);
  // The chair's front face centre (2.75, 1) is 1.75 m ahead and 1 m to the right: u = cx + fx
  // / 1.75.
  const double u_chair = img.width / 2.0 + cam.focal_x() * (1.0 / 1.75);
  EXPECT_EQ(img.instance[img.index(static_cast<int>(u_chair), cv)], 0);
  // Instance 1's pixels form one blob whose world points lie on its box.
  int plant = 0;
  for (std::size_t i = 0; i < img.instance.size(); ++i) {
    if (img.instance[i] != 1) continue;
    ++plant;
    const Vec3& p = img.points_world[i];
    EXPECT_GE(p.x, 2.8 - kTol);
    EXPECT_LE(p.z, 0.8 + kTol);
    EXPECT_LE(std::abs(p.y - 2.0), 0.2 + kTol);
  }
  EXPECT_GT(plant, 50);
}

TEST(DepthCamera, RangeLimitsGiveNoReturn) {
  const RayCaster caster(test::square_room());
  DepthCameraOptions opt;
  opt.max_range = 1.0;
  DepthCamera cam(opt, 1);
  const DepthImage img = cam.capture(caster, {2.0, 2.0, 0.0});
  const std::size_t centre = img.index(img.width / 2, img.height / 2);
  EXPECT_EQ(img.depth[centre], 0.0f);
  EXPECT_EQ(img.instance[centre], kNoHit);
  for (std::size_t i = 0; i < img.depth.size(); ++i) {
    if (img.depth[i] == 0.0f) continue;
    EXPECT_LE((img.points_world[i] - img.origin).norm(), 1.0 + kTol);
    EXPECT_EQ(img.instance[i], kFloorInstance);  // only nearby floor is within 1 m
  }
}

TEST(DepthCamera, NoiseOffIsExactNoiseOnHasConfiguredStddev) {
  const RayCaster caster(test::square_room());
  DepthCameraOptions noisy_opt;
  noisy_opt.range_noise_stddev = 0.02;
  DepthCamera exact(DepthCameraOptions{}, 3);
  DepthCamera noisy(noisy_opt, 3);
  const Pose2 pose{1.5, 2.5, -0.4};
  const DepthImage a = exact.capture(caster, pose);
  const DepthImage b = noisy.capture(caster, pose);
  double sum = 0.0;
  double sum_sq = 0.0;
  int n = 0;
  for (std::size_t i = 0; i < a.depth.size(); ++i) {
    if (a.depth[i] == 0.0f || b.depth[i] == 0.0f) continue;
    const double e = (b.points_world[i] - b.origin).norm() - (a.points_world[i] - a.origin).norm();
    sum += e;
    sum_sq += e * e;
    ++n;
  }
  ASSERT_GT(n, 15000);
  const double mean = sum / n;
  EXPECT_LT(std::abs(mean), 4.0 * 0.02 / std::sqrt(n));
  EXPECT_NEAR(std::sqrt(sum_sq / n - mean * mean), 0.02, 0.001);
  // Exact mode: a second exact camera reproduces the image bit for bit.
  DepthCamera exact2(DepthCameraOptions{}, 99);
  const DepthImage c = exact2.capture(caster, pose);
  EXPECT_EQ(a.depth, c.depth);
  EXPECT_EQ(a.instance, c.instance);
}

TEST(DepthCamera, DeterministicPerSeed) {
  const RayCaster caster(test::square_room());
  DepthCameraOptions opt;
  opt.range_noise_stddev = 0.01;
  DepthCamera a(opt, 11);
  DepthCamera b(opt, 11);
  DepthCamera c(opt, 12);
  const Pose2 pose{2.0, 2.0, 1.0};
  EXPECT_EQ(a.capture(caster, pose).depth, b.capture(caster, pose).depth);
  EXPECT_NE(a.capture(caster, pose).depth, c.capture(caster, pose).depth);
}

TEST(DepthCamera, OptionsValidationAndYaml) {
  EXPECT_TRUE(DepthCameraOptions{}.is_valid(nullptr));
  DepthCameraOptions bad;
  bad.horizontal_fov_deg = 180.0;
  std::string error;
  EXPECT_FALSE(bad.is_valid(&error));
  EXPECT_NE(error.find("horizontal_fov_deg"), std::string::npos);
  EXPECT_THROW(DepthCamera(bad, 1), Error);
  const auto yaml = load_yaml_text("width: 64\nheight: 48\npitch_deg: -5\n", "cam.yaml");
  const DepthCameraOptions read = read_depth_camera_options(ConfigReader(yaml, "cam.yaml"));
  EXPECT_EQ(read.width, 64);
  EXPECT_EQ(read.height, 48);
  EXPECT_DOUBLE_EQ(read.pitch_deg, -5.0);
  EXPECT_THROW(
      read_depth_camera_options(ConfigReader(load_yaml_text("widht: 64\n", "c.yaml"), "c.yaml")),
      Error);
}

// Each side may reach 8192, but not both: a frame is bounded by its pixel count (67 M pixels per
// step took GBs and minutes before), and 1280 x 960 itself is accepted.
TEST(DepthCamera, PixelsPerFrameAreBounded) {
  DepthCameraOptions o;
  o.width = 1280;
  o.height = 960;
  EXPECT_TRUE(o.is_valid(nullptr));
  o.height = 961;
  std::string error;
  EXPECT_FALSE(o.is_valid(&error));
  EXPECT_EQ(error, "width x height: at most 1228800 pixels (1280 x 960), got 1230080");
  o.width = 8192;
  o.height = 1;
  EXPECT_TRUE(o.is_valid(nullptr));
}

}  // namespace
}  // namespace ssr::sim
