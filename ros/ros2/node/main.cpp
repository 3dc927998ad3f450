// SPDX-License-Identifier: Apache-2.0
// ssrzson_ros2: the SSR-ZSON planner as a ROS 2 node on Fast DDS, with TARE's topics (docs/ros2.md).
#include <pthread.h>

#include <csignal>
#include <cstdio>
#include <string>
#include <thread>
#include <vector>

#include "planner_node.hpp"
#include "ssr/core/error.hpp"

namespace {

const char* const kHelp = R"(ssrzson_ros2: the SSR-ZSON object-navigation planner as a ROS 2 node (Fast DDS; no rclcpp).

Usage: ssrzson_ros2 [--ros-args] [--params-file FILE ...] [-p name:=value ...]

Joins DDS domain ROS_DOMAIN_ID (default 0) with ROS 2's topic and type names, so `ros2 topic
echo /way_point` on a Humble or Jazzy machine sees it.
Subscribes  /state_estimation_at_scan (nav_msgs/Odometry), /registered_scan (sensor_msgs/PointCloud2,
            world frame; SensorDataQoS unless scan_qos), /object_detections
            (vision_msgs/Detection3DArray; class_id = a category name or an index into class_names),
            /ssr/instruction (std_msgs/String; each starts an episode, an empty one cancels it),
            /terrain_map (sensor_msgs/PointCloud2 with intensity), /ssr/seed (std_msgs/String).
Publishes   /way_point (geometry_msgs/PointStamped), /ssr/path (nav_msgs/Path), /ssr/goal_reached and
            /sensor_coverage_planner/exploration_finish (std_msgs/Bool, transient local), /runtime
            (std_msgs/Float32, s), /ssr/status (std_msgs/String, transient local), /ssr/markers
            (visualization_msgs/MarkerArray), /ssr/command (ssrzson_msgs/PlannerCommand).
Parameters  (a ros__parameters file under the node name ssrzson_ros2 or /**): planner (ssr), config,
            set (list of key=value), backend (kb), llm_url, llm_model, world_frame (map), cycle_hz (2),
            lookahead_distance (4.0), lookahead_tolerance (0.3), class_names, lidar_offset ([x, y, z]),
            lidar_range (40), lidar_fov_deg (360), camera_range (10), camera_fov_deg (87), seed,
            lockstep (false), budget_cycles and budget_seconds (0: none; the step budget the planner
            is told, as ssrzson run tells it), geofence_polygon ([x0, y0, x1, y1, ...]) or geofence_radius with
            geofence_centre ([x, y]), terrain_threshold (0.5), max_scan_points (500000),
            scan_qos (sensor_data | default), topics (map of role: topic name). See docs/ros2.md.
Bad messages are dropped, counted on /ssr/status and warned about at most every 10 s; without a
target the node publishes a /way_point at the robot and says why on /ssr/status.
)";

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> files, overrides;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--help" || arg == "-h") {
      std::fputs(kHelp, stdout);
      return 0;
    }
    if (arg == "--ros-args") continue;
    if ((arg == "--params-file" || arg == "-p") && i + 1 < argc) {
      (arg == "-p" ? overrides : files).push_back(argv[++i]);
      continue;
    }
    std::fprintf(stderr, "error: ssrzson_ros2: unknown argument '%s' (see --help)\n", arg.c_str());
    return 2;
  }
  // SIGINT and SIGTERM go to one waiting thread (every DDS thread inherits the blocked mask),
  // which stops the node outside any signal handler.
  sigset_t signals;
  sigemptyset(&signals);
  sigaddset(&signals, SIGINT);
  sigaddset(&signals, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &signals, nullptr);
  try {
    ssr::ros2::PlannerNode node(ssr::ros2::read_ros2_settings(files, overrides, "ssrzson_ros2"));
    std::thread([&node, signals] {
      int signal = 0;
      sigwait(&signals, &signal);
      node.stop();
    }).detach();
    node.run();
  } catch (const ssr::Error& e) {
    std::fprintf(stderr, "error: ssrzson_ros2: %s\n", e.what());
    return 2;
  }
  return 0;
}
