// SPDX-License-Identifier: Apache-2.0
#pragma once
// The robot-side messages as plain views, the same for ROS 1 and ROS 2: each front end copies the
// few header fields of its own message type into these (the bulk data is viewed, not copied), and
// one set of readers validates them and says why a message is unusable.
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "yaw_quaternion.hpp"

#include "ssr/core/types.hpp"

namespace ssr::rosio {

/// A message time stamp: ROS 1's ros::Time and ROS 2's builtin_interfaces/Time both carry seconds
/// and nanoseconds. Zero means "unset" in both.
struct Stamp {
  std::int64_t sec = 0;
  std::uint32_t nsec = 0;
  bool is_zero() const { return sec == 0 && nsec == 0; }
  double seconds() const { return static_cast<double>(sec) + nsec * 1e-9; }
  auto operator<=>(const Stamp&) const = default;
};

/// sensor_msgs/PointField's datatype codes (the same numbers in ROS 1 and ROS 2).
enum class FieldType : std::uint8_t { kFloat32 = 7, kFloat64 = 8 };

struct CloudField {
  std::string_view name;
  std::uint32_t offset = 0;
  std::uint8_t datatype = 0;
  std::uint32_t count = 1;
};

/// sensor_msgs/PointCloud2 without its header.
struct CloudView {
  std::vector<CloudField> fields;
  std::uint32_t width = 0, height = 0, point_step = 0, row_step = 0;
  bool is_bigendian = false;
  std::span<const std::uint8_t> data;
  std::size_t points() const { return std::size_t{width} * height; }
};

/// The x, y, z of every point of a cloud with FLOAT32 or FLOAT64 x/y/z fields. False, with `why`,
/// when the layout is malformed (missing fields, sizes that do not add up, big-endian data).
/// Non-finite points are kept: the planner's ObservationGuard drops and counts them.
bool read_cloud(const CloudView& cloud, PointCloud& points, std::string& why);

/// TARE's terrain map (pcl::PointXYZI, intensity = traversal cost): the x, y of every finite
/// point whose intensity exceeds `threshold`. False, with `why`, on a malformed layout or a cloud
/// without an intensity field.
bool read_untraversable(const CloudView& cloud, double threshold, std::vector<Vec2>& cells,
                        std::string& why);

/// Robot pose from odometry: position x, y and the yaw of the orientation; `position` gets the
/// full 3D position (the lidar origin before the mount offset). False when any number is not
/// finite or the quaternion is far from unit length.
bool read_odometry(const Vec3& position_in, const Quaternion& orientation, Pose2& pose,
                   Vec3& position);

/// One hypothesis of a vision_msgs detection: ROS 1's int64 `id` as decimal text, ROS 2's
/// `hypothesis.class_id` as it is.
struct HypothesisView {
  std::string class_id;
  double score = 0;
};

/// vision_msgs/Detection3D: its hypotheses, the bounding-box centre and (ROS 1 only) the number
/// of source-cloud points; none where the message has no source cloud (ROS 2).
struct DetectionView {
  std::vector<HypothesisView> hypotheses;
  Vec3 centre;
  std::optional<std::size_t> source_points;
};

/// Detection::pixel_count of a detection whose support the message does not carry: beyond any
/// `large_pixels`, so the stop decision does not down-weight it as a small one.
inline constexpr int kUnknownSupportPixels = 1 << 30;

struct DetectionReadout {
  std::vector<Detection> detections;
  int unknown_class = 0;  ///< detections whose best hypothesis names no known category
  int malformed = 0;      ///< detections without hypotheses
};

/// The category a class id names: a category of `class_names` by name, else a decimal index
/// into it. Empty when it is neither.
std::string category_of(std::string_view class_id, const std::vector<std::string>& class_names);

/// One ssr::Detection per detection: label and score of its best hypothesis, position = box
/// centre, pixel_count = source-cloud points (kUnknownSupportPixels without a source cloud).
DetectionReadout read_detections(std::span<const DetectionView> detections,
                                 const std::vector<std::string>& class_names);

}  // namespace ssr::rosio
