// SPDX-License-Identifier: Apache-2.0
#pragma once
// Simulated 3D lidar modelled on a Livox Mid-360: 360 deg horizontal, -7..52 deg vertical, a
// regular pattern of `channels` rows x (360 / horizontal_resolution_deg) columns, returns between
// min_range and max_range, optional Gaussian range noise and random dropout (seeded ssr::Rng:
// the same seed and call order give the same scans).
#include <cstdint>
#include <string>
#include <vector>

#include "ssr/core/config.hpp"
#include "ssr/core/geometry.hpp"
#include "ssr/core/random.hpp"
#include "ssr/sim/ray_caster.hpp"

namespace ssr::sim {

struct LidarOptions {
  /// false: the robot has no lidar (the habitat preset); the camera's points stand in for it.
  bool enabled = true;
  double vertical_min_deg = -7.0;          ///< lowest row elevation (Mid-360: -7)
  double vertical_max_deg = 52.0;          ///< highest row elevation (Mid-360: 52)
  int channels = 32;                       ///< rows, evenly spaced from min to max inclusive
  double horizontal_resolution_deg = 1.0;  ///< column spacing over the full 360 deg
  double min_range = 0.1;                  ///< returns closer than this are dropped (m)
  double max_range = 40.0;                 ///< returns farther than this are dropped (m)
  double mount_height = 0.5;               ///< sensor height above the floor (m)
  double mount_forward = 0.0;              ///< sensor offset along the robot heading (m)
  double range_noise_stddev = 0.0;         ///< Gaussian noise on each range (m), 0 = exact
  double dropout_probability = 0.0;        ///< chance that a valid return is lost, in [0, 1)
  /// Rotate the columns by a golden-ratio fraction of a column per scan, so that successive
  /// scans fill the gaps between columns (a stand-in for the Mid-360's non-repetitive pattern).
  bool rotate_pattern = false;
  bool is_valid(std::string* error) const;
};

/// Reads the keys above from a YAML mapping (unknown keys rejected), then validates; throws
/// ssr::Error naming the source and the bad key/value.
LidarOptions read_lidar_options(ConfigReader reader);

class Lidar {
 public:
  /// Throws ssr::Error if the options are invalid.
  Lidar(LidarOptions options, std::uint64_t seed);

  const LidarOptions& options() const { return options_; }
  /// World-frame sensor position for a robot pose.
  Vec3 origin(const Pose2& pose) const;
  /// Number of rays per scan (channels x columns).
  std::size_t ray_count() const { return sensor_dirs_.size(); }
  /// Ray directions in the sensor frame (x forward, z up), row-major by channel.
  const std::vector<Vec3>& sensor_directions() const { return sensor_dirs_; }

  /// World-frame points of all returns within [min_range, max_range]. Advances the noise stream
  /// and the pattern rotation.
  PointCloud scan(const RayCaster& caster, const Pose2& pose);
  /// Azimuth offset (radians) the next scan's columns get from the pattern rotation.
  double next_pattern_offset() const;

 private:
  LidarOptions options_;
  Rng rng_;
  std::uint64_t scans_ = 0;
  double column_spacing_ = 0.0;  ///< radians
  std::vector<Vec3> sensor_dirs_;
  // Where ray i of sensor_dirs_ sits in dirs_/hits_: cast in 4 x 4 tiles, not row by row
  // (tiled_cast_slots), which is faster; the points still come out in row-major order.
  std::vector<std::uint32_t> cast_slot_;
  std::vector<Vec3> dirs_;  // reused buffers: this scan's world directions, in cast order
  std::vector<RayHit> hits_;
};

}  // namespace ssr::sim
