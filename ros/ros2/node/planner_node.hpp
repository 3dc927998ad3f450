// SPDX-License-Identifier: Apache-2.0
#pragma once
// ssrzson_ros2: the planner on ROS 2's wire protocol. A thin front end of NodeCore (node_core.hpp,
// shared with the ROS 1 node): Fast DDS readers and writers on ROS 2's topics, message views in,
// messages out. All node logic runs on the thread that calls run().
#include <atomic>
#include <optional>
#include <string>
#include <vector>

#include "dds.hpp"
#include "messages.hpp"
#include "node_core.hpp"
#include "params.hpp"

namespace ssr::ros2 {

class PlannerNode final : private rosio::NodeOutput {
 public:
  /// Joins the domain and makes the readers and writers; throws ssr::Error.
  explicit PlannerNode(Ros2Settings settings);
  ~PlannerNode() override { participant_.close(); }  // before the listeners go
  PlannerNode(const PlannerNode&) = delete;
  PlannerNode& operator=(const PlannerNode&) = delete;
  /// Handles messages and runs cycles until stop() (callable from a signal handler's thread).
  void run();
  void stop() { mailbox_.stop(); }

 private:
  rosio::Stamp now() override;
  void way_point(const rosio::Stamp& stamp, const Vec3& point) override;
  void way_pose(const rosio::Stamp& stamp, const Vec3& point, double yaw) override;
  void path(const rosio::Stamp& stamp, const std::vector<Vec2>& path) override;
  void goal_reached(bool reached) override;
  void runtime(double seconds) override;
  void status(const std::string& text) override;
  void command(const rosio::CommandReport& report) override;
  bool markers_wanted() override;
  void markers(const std::vector<rosio::MarkerLayer>& layers, const rosio::Stamp& stamp) override;
  void info(const std::string& text) override;
  void warn(const std::string& text) override;
  msg::Header header(const rosio::Stamp& stamp) const;

  Ros2Settings settings_;
  std::optional<std::uint64_t> seed_from_topic_;  ///< the newest /ssr/seed
  rosio::NodeCore core_;
  Mailbox mailbox_;
  Participant participant_;
  Writer<msg::PointStamped, msg::PointStampedType> way_point_;
  Writer<msg::PoseStamped, msg::PoseStampedType> way_pose_;
  Writer<msg::Path, msg::PathType> path_;
  Writer<msg::Bool, msg::BoolType> goal_reached_, finish_;
  Writer<msg::Float32, msg::Float32Type> runtime_;
  Writer<msg::String, msg::StringType> status_;
  Writer<msg::MarkerArray, msg::MarkerArrayType> markers_;
  Writer<msg::PlannerCommand, msg::PlannerCommandType> command_;
  Reader<msg::Odometry, msg::OdometryType> odometry_;
  Reader<msg::PointCloud2, msg::PointCloud2Type> scan_;
  Reader<msg::Detection3DArray, msg::Detection3DArrayType> detections_;
  Reader<msg::String, msg::StringType> instruction_, seed_;
  Reader<msg::PointCloud2, msg::PointCloud2Type> terrain_;
};

}  // namespace ssr::ros2
