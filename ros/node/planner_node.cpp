// SPDX-License-Identifier: Apache-2.0
#include "planner_node.hpp"

#include "ssr/core/error.hpp"

#include <ros/master.h>

#include "conversions.hpp"
#include "markers.hpp"
#include "read_settings.hpp"

namespace ssr::rosio {
namespace {

msg::Bool bool_msg(bool value) {
  msg::Bool msg;
  msg.data = value;
  return msg;
}

}  // namespace

PlannerNode::PlannerNode(ros::NodeHandle nh, ros::NodeHandle private_nh, NodeSettings settings)
    : nh_(std::move(nh)),
      private_nh_(std::move(private_nh)),
      core_(std::move(settings), *this, [this] { return read_seed(private_nh_); }) {
  connect();
  const NodeSettings& s = core_.settings();
  if (!s.lockstep) {
    cycle_timer_ = nh_.createTimer(ros::Duration(1.0 / s.cycle_hz),
                                   [this](const ros::TimerEvent&) { core_.on_timer(); });
  }
  master_timer_ = nh_.createWallTimer(ros::WallDuration(1.0), &PlannerNode::on_master_check, this);
  ROS_INFO("ssrzson_ros: planner '%s', %zu class names, world frame '%s'%s%s", s.planner.c_str(),
           s.class_names.size(), s.world_frame.c_str(), s.lockstep ? ", lockstep" : "",
           s.geofence ? ", geofence" : "");
}

void PlannerNode::connect() {
  // roscpp registers a topic with the master only when the process has no subscription or
  // publication on it yet, so the old handles go first.
  for (ros::Subscriber* sub :
       {&odometry_sub_, &scan_sub_, &detections_sub_, &instruction_sub_, &terrain_sub_})
    sub->shutdown();
  for (ros::Publisher* pub : {&way_point_pub_, &way_pose_pub_, &path_pub_, &goal_reached_pub_, &finish_pub_,
                              &runtime_pub_, &status_pub_, &markers_pub_, &command_pub_}) {
    pub->shutdown();
  }
  // Relative names: TARE's topics in the root namespace, movable by a namespace or remapping.
  odometry_sub_ = nh_.subscribe("state_estimation_at_scan", 5, &PlannerNode::on_odometry, this);
  scan_sub_ = nh_.subscribe("registered_scan", 2, &PlannerNode::on_scan, this);
  detections_sub_ = nh_.subscribe("object_detections", 10, &PlannerNode::on_detections, this);
  instruction_sub_ = nh_.subscribe("ssr/instruction", 2, &PlannerNode::on_instruction, this);
  terrain_sub_ = nh_.subscribe("terrain_map", 1, &PlannerNode::on_terrain, this);
  way_point_pub_ = nh_.advertise<msg::PointStamped>("way_point", 5);
  way_pose_pub_ = nh_.advertise<msg::PoseStamped>("way_pose", 5);
  path_pub_ = nh_.advertise<msg::Path>("ssr/path", 2);
  goal_reached_pub_ = nh_.advertise<msg::Bool>("ssr/goal_reached", 2, true);
  finish_pub_ = nh_.advertise<msg::Bool>("sensor_coverage_planner/exploration_finish", 2, true);
  runtime_pub_ = nh_.advertise<msg::Float32>("runtime", 5);
  status_pub_ = nh_.advertise<msg::String>("ssr/status", 5, true);
  markers_pub_ = nh_.advertise<msg::MarkerArray>("ssr/markers", 1);
  command_pub_ = nh_.advertise<msg::PlannerCommand>("ssr/command", 10);
}

// roscpp does not re-register with a master that restarted; without this the node would keep
// running but no new subscriber or publisher could ever find it again.
void PlannerNode::on_master_check(const ros::WallTimerEvent&) {
  const bool up = ros::master::check();
  if (up && !master_was_up_) {
    ROS_WARN("ssrzson_ros: the ROS master is back; registering topics again");
    connect();
  }
  master_was_up_ = up;
}

void PlannerNode::on_odometry(const boost::shared_ptr<const msg::Odometry>& msg) {
  const auto& p = msg->pose.pose.position;
  const auto& o = msg->pose.pose.orientation;
  core_.on_odometry(msg->header.frame_id, stamp_of(msg->header.stamp), {p.x, p.y, p.z},
                    {o.x, o.y, o.z, o.w});
}

void PlannerNode::on_scan(const boost::shared_ptr<const msg::PointCloud2>& msg) {
  core_.on_scan(msg->header.frame_id, stamp_of(msg->header.stamp), cloud_view(*msg));
}

void PlannerNode::on_detections(const boost::shared_ptr<const msg::Detection3DArray>& msg) {
  core_.on_detections(msg->header.frame_id, stamp_of(msg->header.stamp), detection_views(*msg));
}

void PlannerNode::on_instruction(const boost::shared_ptr<const msg::String>& msg) {
  try {
    core_.set_budget(read_budget(private_nh_));
  } catch (const Error& e) {
    ROS_WARN("ssrzson_ros: %s; the episode has no budget", e.what());
    core_.set_budget({});
  }
  core_.on_instruction(msg::str(msg->data));
}

void PlannerNode::on_terrain(const boost::shared_ptr<const msg::PointCloud2>& msg) {
  core_.on_terrain(msg->header.frame_id, cloud_view(*msg));
}

Stamp PlannerNode::now() { return stamp_of(ros::Time::now()); }

void PlannerNode::way_point(const Stamp& stamp, const Vec3& point) {
  msg::PointStamped way_point;
  way_point.header.stamp = ros_time(stamp);
  way_point.header.frame_id = msg::text(core_.settings().world_frame);
  way_point.point.x = point.x;
  way_point.point.y = point.y;
  way_point.point.z = point.z;
  way_point_pub_.publish(way_point);
}

void PlannerNode::way_pose(const Stamp& stamp, const Vec3& point, double yaw) {
  msg::PoseStamped pose;
  pose.header.stamp = ros_time(stamp);
  pose.header.frame_id = msg::text(core_.settings().world_frame);
  pose.pose.position.x = point.x;
  pose.pose.position.y = point.y;
  pose.pose.position.z = point.z;
  const Quaternion q = quaternion_of_yaw(yaw);
  pose.pose.orientation.x = q.x;
  pose.pose.orientation.y = q.y;
  pose.pose.orientation.z = q.z;
  pose.pose.orientation.w = q.w;
  way_pose_pub_.publish(pose);
}

void PlannerNode::path(const Stamp& stamp, const std::vector<Vec2>& path) {
  msg::Path out;
  out.header.stamp = ros_time(stamp);
  out.header.frame_id = msg::text(core_.settings().world_frame);
  for (const Vec2& p : path) {
    msg::PoseStamped pose;
    pose.header = out.header;
    pose.pose.position.x = p.x;
    pose.pose.position.y = p.y;
    pose.pose.orientation.w = 1;
    out.poses.push_back(pose);
  }
  path_pub_.publish(out);
}

void PlannerNode::goal_reached(bool reached) {
  goal_reached_pub_.publish(bool_msg(reached));
  finish_pub_.publish(bool_msg(reached));
}

void PlannerNode::runtime(double seconds) {
  msg::Float32 runtime;
  runtime.data = static_cast<float>(seconds);
  runtime_pub_.publish(runtime);
}

void PlannerNode::status(const std::string& text) {
  msg::String status;
  status.data = msg::text(text);
  status_pub_.publish(status);
}

void PlannerNode::command(const CommandReport& r) {
  msg::PlannerCommand cmd;
  cmd.header.stamp = ros_time(r.stamp);
  cmd.header.frame_id = msg::text(core_.settings().world_frame);
  cmd.planner = msg::text(r.planner);
  cmd.instruction = msg::text(r.instruction);
  cmd.goal_category = msg::text(r.goal_category);
  for (const Vec2& p : r.path) {
    msg::Point point;
    point.x = p.x;
    point.y = p.y;
    cmd.path.push_back(point);
  }
  cmd.stop = r.stop;
  cmd.reason = msg::text(r.reason);
  cmd.mode = msg::text(r.mode);
  cmd.planning_ms = r.planning_ms;
  cmd.has_heading = r.heading.has_value();
  cmd.heading = r.heading.value_or(0.0);
  command_pub_.publish(cmd);
}

bool PlannerNode::markers_wanted() { return markers_pub_.getNumSubscribers() > 0; }

void PlannerNode::markers(const std::vector<MarkerLayer>& layers, const Stamp& stamp) {
  markers_pub_.publish(marker_array(layers, core_.settings().world_frame, ros_time(stamp)));
}

void PlannerNode::info(const std::string& text) { ROS_INFO("ssrzson_ros: %s", text.c_str()); }
void PlannerNode::warn(const std::string& text) { ROS_WARN("ssrzson_ros: %s", text.c_str()); }

}  // namespace ssr::rosio
