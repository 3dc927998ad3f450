// SPDX-License-Identifier: Apache-2.0
#include "ssr/sim/lidar.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "ssr/core/error.hpp"

namespace ssr::sim {
namespace {

constexpr double kDegToRad = M_PI / 180.0;
constexpr double kFullTurnDeg = 360.0;

// Vertical field limits a lidar can physically have.
constexpr double kMaxAbsElevationDeg = 90.0;
// A pattern finer than this or with more rows than kMaxChannels is a config mistake, not a sensor.
constexpr double kMinResolutionDeg = 0.01;
constexpr int kMaxChannels = 4096;
// Rays per scan (channels x columns): each costs a ray cast and 24 bytes of direction, and its
// point is fused into the planner's map every step. 2^20 is 90 times the default 32 x 360.
constexpr double kMaxRaysPerScan = 1 << 20;
// Fractional part of the golden ratio: offsets k * this (mod 1) spread evenly over [0, 1).
constexpr double kGoldenFraction = 0.61803398874989485;

Vec3 rotate_yaw(const Vec3& v, double c, double s) {
  return {c * v.x - s * v.y, s * v.x + c * v.y, v.z};
}

}  // namespace

bool LidarOptions::is_valid(std::string* error) const {
  auto bad = [&](const std::string& message) {
    if (error) *error = message;
    return false;
  };
  if (!(vertical_min_deg >= -kMaxAbsElevationDeg && vertical_max_deg <= kMaxAbsElevationDeg &&
        vertical_min_deg <= vertical_max_deg)) {
    return bad("vertical_min_deg/vertical_max_deg: need -90 <= min <= max <= 90, got " +
               std::to_string(vertical_min_deg) + " and " + std::to_string(vertical_max_deg));
  }
  if (!(channels >= 1 && channels <= kMaxChannels))
    return bad("channels: must be in [1, 4096], got " + std::to_string(channels));
  if (channels > 1 && vertical_min_deg == vertical_max_deg)
    return bad("channels: several rows need vertical_min_deg < vertical_max_deg");
  if (!(horizontal_resolution_deg >= kMinResolutionDeg &&
        horizontal_resolution_deg <= kFullTurnDeg)) {
    return bad("horizontal_resolution_deg: must be in [0.01, 360], got " +
               std::to_string(horizontal_resolution_deg));
  }
  const double rays = channels * std::max(1.0, std::round(kFullTurnDeg / horizontal_resolution_deg));
  if (rays > kMaxRaysPerScan) {
    return bad("channels x 360 / horizontal_resolution_deg: at most 1048576 rays per scan, got " +
               std::to_string(static_cast<long long>(rays)));
  }
  if (!(min_range >= 0.0)) return bad("min_range: must be >= 0, got " + std::to_string(min_range));
  if (!(max_range > min_range && std::isfinite(max_range))) {
    return bad("max_range: must be finite and > min_range, got " + std::to_string(max_range));
  }
  if (!std::isfinite(mount_height)) return bad("mount_height: must be finite");
  if (!std::isfinite(mount_forward)) return bad("mount_forward: must be finite");
  if (!(range_noise_stddev >= 0.0 && std::isfinite(range_noise_stddev))) {
    return bad("range_noise_stddev: must be >= 0, got " + std::to_string(range_noise_stddev));
  }
  if (!(dropout_probability >= 0.0 && dropout_probability < 1.0)) {
    return bad("dropout_probability: must be in [0, 1), got " +
               std::to_string(dropout_probability));
  }
  return true;
}

LidarOptions read_lidar_options(ConfigReader reader) {
  LidarOptions o;
  reader.get("enabled", o.enabled);
  reader.get("vertical_min_deg", o.vertical_min_deg);
  reader.get("vertical_max_deg", o.vertical_max_deg);
  reader.get("channels", o.channels);
  reader.get("horizontal_resolution_deg", o.horizontal_resolution_deg);
  reader.get("min_range", o.min_range);
  reader.get("max_range", o.max_range);
  reader.get("mount_height", o.mount_height);
  reader.get("mount_forward", o.mount_forward);
  reader.get("range_noise_stddev", o.range_noise_stddev);
  reader.get("dropout_probability", o.dropout_probability);
  reader.get("rotate_pattern", o.rotate_pattern);
  reader.finish();
  std::string error;
  if (!o.is_valid(&error)) throw Error(reader.source() + ": " + reader.path("") + error);
  return o;
}

Lidar::Lidar(LidarOptions options, std::uint64_t seed) : options_(options), rng_(seed) {
  std::string error;
  if (!options_.is_valid(&error)) throw Error("lidar options: " + error);
  const int columns =
      std::max(1, static_cast<int>(std::lround(kFullTurnDeg / options_.horizontal_resolution_deg)));
  column_spacing_ = 2.0 * M_PI / columns;
  sensor_dirs_.reserve(static_cast<std::size_t>(columns) * options_.channels);
  for (int row = 0; row < options_.channels; ++row) {
    const double t =
        options_.channels > 1 ? static_cast<double>(row) / (options_.channels - 1) : 0.0;
    const double elevation =
        (options_.vertical_min_deg + t * (options_.vertical_max_deg - options_.vertical_min_deg)) *
        kDegToRad;
    for (int col = 0; col < columns; ++col) {
      const double azimuth = 2.0 * M_PI * col / columns;
      sensor_dirs_.push_back({std::cos(elevation) * std::cos(azimuth),
                              std::cos(elevation) * std::sin(azimuth), std::sin(elevation)});
    }
  }
  cast_slot_ = tiled_cast_slots(static_cast<std::size_t>(options_.channels), static_cast<std::size_t>(columns));
}

Vec3 Lidar::origin(const Pose2& pose) const {
  return {pose.x + options_.mount_forward * std::cos(pose.yaw),
          pose.y + options_.mount_forward * std::sin(pose.yaw), options_.mount_height};
}

double Lidar::next_pattern_offset() const {
  if (!options_.rotate_pattern) return 0.0;
  const double turns = static_cast<double>(scans_) * kGoldenFraction;
  return (turns - std::floor(turns)) * column_spacing_;
}

PointCloud Lidar::scan(const RayCaster& caster, const Pose2& pose) {
  if (!is_finite(pose)) throw Error("Lidar::scan: pose must be finite");
  const Vec3 o = origin(pose);
  const double heading = pose.yaw + next_pattern_offset();
  ++scans_;
  const double c = std::cos(heading);
  const double s = std::sin(heading);
  dirs_.resize(sensor_dirs_.size());
  for (std::size_t i = 0; i < sensor_dirs_.size(); ++i) dirs_[cast_slot_[i]] = rotate_yaw(sensor_dirs_[i], c, s);
  caster.cast_batch(o, dirs_, options_.max_range, hits_);

  // Row-major order, so the noise draws and the point order do not depend on the cast order.
  PointCloud points;
  points.reserve(hits_.size());
  for (std::size_t i = 0; i < sensor_dirs_.size(); ++i) {
    const RayHit& hit = hits_[cast_slot_[i]];
    if (hit.instance == kNoHit) continue;
    double range = hit.distance;
    if (range < options_.min_range) continue;  // inside the blind zone: no return
    if (options_.dropout_probability > 0.0 && rng_.bernoulli(options_.dropout_probability))
      continue;
    if (options_.range_noise_stddev > 0.0) {
      range += rng_.normal(0.0, options_.range_noise_stddev);
      if (range < options_.min_range || range > options_.max_range) continue;
      points.push_back(o + dirs_[cast_slot_[i]] * range);
    } else {
      points.push_back(hit.point);
    }
  }
  return points;
}

}  // namespace ssr::sim
