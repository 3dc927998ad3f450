// SPDX-License-Identifier: Apache-2.0
#pragma once
// Simulated depth camera modelled on a RealSense D435i: pinhole, 87 x 58 deg field of view,
// returns between min_range and max_range, per-pixel depth (along the optical axis, as the
// D435i reports it), instance id and world point; optional Gaussian range noise (seeded).
// Pixel (u, v): u to the right, v down, row-major; continuous coordinate u = 0 is the left
// image edge, u = width the right edge.
#include <cstdint>
#include <string>
#include <vector>

#include "ssr/core/config.hpp"
#include "ssr/core/geometry.hpp"
#include "ssr/core/random.hpp"
#include "ssr/sim/ray_caster.hpp"

namespace ssr::sim {

struct DepthCameraOptions {
  int width = 160;                   ///< pixels
  int height = 120;                  ///< pixels
  double horizontal_fov_deg = 87.0;  ///< D435i depth FOV
  double vertical_fov_deg = 58.0;
  double min_range = 0.2;           ///< range along the ray (m); closer returns are dropped
  double max_range = 10.0;          ///< range along the ray (m); farther returns are dropped
  double mount_height = 0.4;        ///< optical centre above the floor (m)
  double mount_forward = 0.0;       ///< offset along the robot heading (m)
  double pitch_deg = 0.0;           ///< tilt of the optical axis, positive = up
  double range_noise_stddev = 0.0;  ///< Gaussian noise on the range (m), 0 = exact
  /// true: the frame's points are the planner's point cloud (Observation::lidar_world, with the
  /// optical centre as lidar_origin), as on a camera-only robot; needs lidar.enabled: false.
  bool point_cloud = false;
  bool is_valid(std::string* error) const;
};

/// Reads the keys above from a YAML mapping (unknown keys rejected), then validates.
DepthCameraOptions read_depth_camera_options(ConfigReader reader);

/// Nominal image size detector pixel counts are expressed in (Habitat's 640 x 480 RGB-D frame):
/// a frame rendered at lower resolution scales its counts by this many pixels per pixel.
inline constexpr double kNominalPixels = 640.0 * 480.0;
double nominal_pixel_scale(int width, int height);

struct DepthImage {
  int width = 0;
  int height = 0;
  std::vector<float> depth;        ///< metres along the optical axis, 0 = no return
  std::vector<int> instance;       ///< kNoHit where depth == 0
  std::vector<Vec3> points_world;  ///< (0,0,0) where depth == 0
  Vec3 origin;                     ///< optical centre, world frame
  double focal_x = 0;              ///< pixels (0 = unknown: the detector then assumes full visibility)
  double focal_y = 0;
  /// Nominal (640 x 480) pixels per rendered pixel: detector pixel counts are scaled by it.
  double pixel_scale = 1.0;
  std::size_t index(int u, int v) const { return static_cast<std::size_t>(v) * width + u; }
  bool valid(int u, int v) const { return depth[index(u, v)] > 0.0f; }
  /// The world points of every pixel with a return (row-major order).
  PointCloud valid_points() const;
};

class DepthCamera {
 public:
  /// Throws ssr::Error if the options are invalid.
  DepthCamera(DepthCameraOptions options, std::uint64_t seed);

  const DepthCameraOptions& options() const { return options_; }
  Vec3 origin(const Pose2& pose) const;
  /// Unit ray through continuous pixel coordinates (u, v) in the camera frame
  /// (x forward, y left, z up, before pitch).
  Vec3 camera_direction(double u, double v) const;
  /// The same ray in the world frame for a robot pose (pitch and yaw applied).
  Vec3 world_direction(const Pose2& pose, double u, double v) const;
  double focal_x() const { return fx_; }  ///< pixels
  double focal_y() const { return fy_; }

  /// Renders one frame. Advances the noise stream.
  DepthImage capture(const RayCaster& caster, const Pose2& pose);

 private:
  DepthCameraOptions options_;
  Rng rng_;
  double fx_ = 0.0;
  double fy_ = 0.0;
  std::vector<Vec3> pitched_dirs_;  ///< per pixel centre, robot frame before yaw
  std::vector<double> axial_;       ///< per pixel: cosine of the angle to the optical axis
  std::vector<Vec3> dirs_;          ///< reused: this frame's world directions
  std::vector<RayHit> hits_;
};

}  // namespace ssr::sim
