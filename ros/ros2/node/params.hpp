// SPDX-License-Identifier: Apache-2.0
#pragma once
// ssrzson_ros2's parameters: a ROS 2 parameter file (`<node name or /**>: ros__parameters: ...`,
// as `ros2 run ... --ros-args --params-file FILE` reads it) plus `-p name:=value` overrides.
// docs/ros2.md lists them.
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "dds.hpp"
#include "node_settings.hpp"
#include "ssr/planning/policy.hpp"

namespace ssr::ros2 {

/// Topic names by role (the ROS 1 node's names, in the root namespace).
struct Topics {
  std::string odometry = "/state_estimation_at_scan", scan = "/registered_scan",
              detections = "/object_detections", instruction = "/ssr/instruction",
              terrain = "/terrain_map", seed = "/ssr/seed", way_point = "/way_point", way_pose = "/way_pose",
              path = "/ssr/path", goal_reached = "/ssr/goal_reached",
              finish = "/sensor_coverage_planner/exploration_finish", runtime = "/runtime",
              status = "/ssr/status", markers = "/ssr/markers", command = "/ssr/command";
};

struct Ros2Settings {
  rosio::NodeSettings node;
  Topics topics;
  Qos scan_qos = Qos::kSensorData;  ///< scan_qos: rclcpp's SensorDataQoS by default
  std::optional<std::uint64_t> seed;  ///< seed; else the newest /ssr/seed, else 0
  planning::EpisodeBudget budget;     ///< budget_cycles, budget_seconds: told to every episode's planner
};

/// `files` in order, then the `name:=value` overrides (values are YAML scalars or lists).
/// Throws ssr::Error "<file>: <parameter>: problem".
Ros2Settings read_ros2_settings(const std::vector<std::string>& files,
                                const std::vector<std::string>& overrides,
                                const std::string& node_name);

}  // namespace ssr::ros2
