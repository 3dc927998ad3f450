// SPDX-License-Identifier: Apache-2.0
#pragma once
// ssrzson_ros: the planner behind TARE's topics. A thin ROS 1 front end of NodeCore (node_core.hpp,
// shared with ssrzson_ros2): roscpp subscriptions and publications, message views in, messages out.
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <ros/ros.h>

#include "messages.hpp"

#include "node_core.hpp"

namespace ssr::rosio {

/// What a bag replay did; `cycles` holds one line per planner cycle (format_cycle()).
struct ReplaySummary {
  std::int64_t messages = 0;
  std::vector<std::string> cycles;
  std::map<std::string, std::int64_t> dropped;
};

class PlannerNode final : private NodeOutput {
 public:
  /// Builds the node logic (throws ssr::Error on bad settings), then subscribes and advertises.
  PlannerNode(ros::NodeHandle nh, ros::NodeHandle private_nh, NodeSettings settings);

  const std::map<std::string, std::int64_t>& dropped() const { return core_.dropped(); }

  /// Feeds the messages of a bag (on the subscribed topics) through the live callbacks, in bag
  /// order; without ~lockstep a cycle runs on a scan whenever ~cycle_hz of bag time has passed.
  /// Outputs are published as live. Throws ssr::Error when the bag cannot be read.
  ReplaySummary replay(const std::string& path);

 private:
  void connect();
  void on_odometry(const boost::shared_ptr<const msg::Odometry>& msg);
  void on_scan(const boost::shared_ptr<const msg::PointCloud2>& msg);
  void on_detections(const boost::shared_ptr<const msg::Detection3DArray>& msg);
  void on_instruction(const boost::shared_ptr<const msg::String>& msg);
  void on_terrain(const boost::shared_ptr<const msg::PointCloud2>& msg);
  void on_master_check(const ros::WallTimerEvent& event);

  // NodeOutput
  Stamp now() override;
  void way_point(const Stamp& stamp, const Vec3& point) override;
  void way_pose(const Stamp& stamp, const Vec3& point, double yaw) override;
  void path(const Stamp& stamp, const std::vector<Vec2>& path) override;
  void goal_reached(bool reached) override;
  void runtime(double seconds) override;
  void status(const std::string& text) override;
  void command(const CommandReport& report) override;
  bool markers_wanted() override;
  void markers(const std::vector<MarkerLayer>& layers, const Stamp& stamp) override;
  void info(const std::string& text) override;
  void warn(const std::string& text) override;

  ros::NodeHandle nh_;
  ros::NodeHandle private_nh_;
  NodeCore core_;

  ros::Subscriber odometry_sub_, scan_sub_, detections_sub_, instruction_sub_, terrain_sub_;
  ros::Publisher way_point_pub_, way_pose_pub_, path_pub_, goal_reached_pub_, finish_pub_, runtime_pub_,
      status_pub_, markers_pub_, command_pub_;
  ros::Timer cycle_timer_;
  ros::WallTimer master_timer_;
  bool master_was_up_ = true;
};

}  // namespace ssr::rosio
