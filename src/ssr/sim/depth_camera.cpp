// SPDX-License-Identifier: Apache-2.0
#include "ssr/sim/depth_camera.hpp"

#include <cmath>
#include <string>

#include "ssr/core/error.hpp"

namespace ssr::sim {
namespace {

constexpr double kDegToRad = M_PI / 180.0;
// A pinhole camera needs a field of view strictly inside (0, 180) degrees.
constexpr double kMaxFovDeg = 179.0;
constexpr int kMaxPixelsPerSide = 8192;
// Pixels per frame: each is a ray cast, a depth value and a world point every step (1920 x 1080
// took 0.7 s and 380 MB per step). 4 times Habitat's 640 x 480.
constexpr long long kMaxPixels = 1280LL * 960LL;
constexpr double kMaxAbsPitchDeg = 90.0;

Vec3 rotate_yaw(const Vec3& v, double c, double s) {
  return {c * v.x - s * v.y, s * v.x + c * v.y, v.z};
}

// Positive pitch turns the forward axis (x) towards up (z).
Vec3 rotate_pitch(const Vec3& v, double pitch) {
  const double c = std::cos(pitch);
  const double s = std::sin(pitch);
  return {c * v.x - s * v.z, v.y, s * v.x + c * v.z};
}

}  // namespace

bool DepthCameraOptions::is_valid(std::string* error) const {
  auto bad = [&](const std::string& message) {
    if (error) *error = message;
    return false;
  };
  if (!(width >= 1 && width <= kMaxPixelsPerSide))
    return bad("width: must be in [1, 8192], got " + std::to_string(width));
  if (!(height >= 1 && height <= kMaxPixelsPerSide))
    return bad("height: must be in [1, 8192], got " + std::to_string(height));
  if (static_cast<long long>(width) * height > kMaxPixels) {
    return bad("width x height: at most 1228800 pixels (1280 x 960), got " +
               std::to_string(static_cast<long long>(width) * height));
  }
  if (!(horizontal_fov_deg > 0.0 && horizontal_fov_deg <= kMaxFovDeg)) {
    return bad("horizontal_fov_deg: must be in (0, 179], got " +
               std::to_string(horizontal_fov_deg));
  }
  if (!(vertical_fov_deg > 0.0 && vertical_fov_deg <= kMaxFovDeg)) {
    return bad("vertical_fov_deg: must be in (0, 179], got " + std::to_string(vertical_fov_deg));
  }
  if (!(min_range >= 0.0)) return bad("min_range: must be >= 0, got " + std::to_string(min_range));
  if (!(max_range > min_range && std::isfinite(max_range))) {
    return bad("max_range: must be finite and > min_range, got " + std::to_string(max_range));
  }
  if (!std::isfinite(mount_height)) return bad("mount_height: must be finite");
  if (!std::isfinite(mount_forward)) return bad("mount_forward: must be finite");
  if (!(std::abs(pitch_deg) <= kMaxAbsPitchDeg))
    return bad("pitch_deg: must be in [-90, 90], got " + std::to_string(pitch_deg));
  if (!(range_noise_stddev >= 0.0 && std::isfinite(range_noise_stddev))) {
    return bad("range_noise_stddev: must be >= 0, got " + std::to_string(range_noise_stddev));
  }
  return true;
}

DepthCameraOptions read_depth_camera_options(ConfigReader reader) {
  DepthCameraOptions o;
  reader.get("width", o.width);
  reader.get("height", o.height);
  reader.get("horizontal_fov_deg", o.horizontal_fov_deg);
  reader.get("vertical_fov_deg", o.vertical_fov_deg);
  reader.get("min_range", o.min_range);
  reader.get("max_range", o.max_range);
  reader.get("mount_height", o.mount_height);
  reader.get("mount_forward", o.mount_forward);
  reader.get("pitch_deg", o.pitch_deg);
  reader.get("range_noise_stddev", o.range_noise_stddev);
  reader.get("point_cloud", o.point_cloud);
  reader.finish();
  std::string error;
  if (!o.is_valid(&error)) throw Error(reader.source() + ": " + reader.path("") + error);
  return o;
}

double nominal_pixel_scale(int width, int height) {
  return kNominalPixels / (static_cast<double>(width) * static_cast<double>(height));
}

PointCloud DepthImage::valid_points() const {
  PointCloud out;
  out.reserve(depth.size());
  for (std::size_t i = 0; i < depth.size(); ++i) {
    if (depth[i] > 0.0f) out.push_back(points_world[i]);
  }
  return out;
}

DepthCamera::DepthCamera(DepthCameraOptions options, std::uint64_t seed)
    : options_(options), rng_(seed) {
  std::string error;
  if (!options_.is_valid(&error)) throw Error("depth camera options: " + error);
  fx_ = 0.5 * options_.width / std::tan(0.5 * options_.horizontal_fov_deg * kDegToRad);
  fy_ = 0.5 * options_.height / std::tan(0.5 * options_.vertical_fov_deg * kDegToRad);
  const std::size_t n = static_cast<std::size_t>(options_.width) * options_.height;
  pitched_dirs_.reserve(n);
  axial_.reserve(n);
  for (int v = 0; v < options_.height; ++v) {
    for (int u = 0; u < options_.width; ++u) {
      const Vec3 d = camera_direction(u + 0.5, v + 0.5);
      pitched_dirs_.push_back(rotate_pitch(d, options_.pitch_deg * kDegToRad));
      axial_.push_back(d.x);  // depth = range * (camera-frame x of the unit ray)
    }
  }
}

Vec3 DepthCamera::origin(const Pose2& pose) const {
  return {pose.x + options_.mount_forward * std::cos(pose.yaw),
          pose.y + options_.mount_forward * std::sin(pose.yaw), options_.mount_height};
}

Vec3 DepthCamera::camera_direction(double u, double v) const {
  const double right = (u - 0.5 * options_.width) / fx_;
  const double down = (v - 0.5 * options_.height) / fy_;
  const Vec3 d{1.0, -right, -down};
  return d * (1.0 / d.norm());
}

Vec3 DepthCamera::world_direction(const Pose2& pose, double u, double v) const {
  const Vec3 d = rotate_pitch(camera_direction(u, v), options_.pitch_deg * kDegToRad);
  return rotate_yaw(d, std::cos(pose.yaw), std::sin(pose.yaw));
}

DepthImage DepthCamera::capture(const RayCaster& caster, const Pose2& pose) {
  if (!is_finite(pose)) throw Error("DepthCamera::capture: pose must be finite");
  const int w = options_.width;
  const int h = options_.height;
  const std::size_t n = static_cast<std::size_t>(w) * h;
  DepthImage image;
  image.width = w;
  image.height = h;
  image.origin = origin(pose);
  image.focal_x = fx_;
  image.focal_y = fy_;
  image.pixel_scale = nominal_pixel_scale(w, h);
  image.depth.assign(n, 0.0f);
  image.instance.assign(n, kNoHit);
  image.points_world.assign(n, Vec3{});

  const double c = std::cos(pose.yaw);
  const double s = std::sin(pose.yaw);
  dirs_.resize(n);
  for (std::size_t i = 0; i < n; ++i) dirs_[i] = rotate_yaw(pitched_dirs_[i], c, s);
  caster.cast_batch(image.origin, dirs_, options_.max_range, hits_);
  for (std::size_t i = 0; i < n; ++i) {
    if (hits_[i].instance == kNoHit) continue;
    double range = hits_[i].distance;
    if (range < options_.min_range) continue;
    Vec3 point = hits_[i].point;
    if (options_.range_noise_stddev > 0.0) {
      range += rng_.normal(0.0, options_.range_noise_stddev);
      if (range < options_.min_range || range > options_.max_range) continue;
      point = image.origin + dirs_[i] * range;
    }
    image.depth[i] = static_cast<float>(range * axial_[i]);
    image.instance[i] = hits_[i].instance;
    image.points_world[i] = point;
  }
  return image;
}

}  // namespace ssr::sim
