// SPDX-License-Identifier: Apache-2.0
#include "sim_bridge.hpp"

#include <chrono>
#include <map>
#include <optional>

#include <ros/ros.h>

#include "bag_recorder.hpp"
#include "conversions.hpp"
#include "messages.hpp"
#include "ssr/core/error.hpp"

namespace ssr::rosio {
namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

// The planner's side as the bridge sees it: the newest answers on the node's topics.
struct PlannerAnswers {
  std::map<ros::Time, msg::PlannerCommand> commands;  ///< lockstep: by the stamp they answer
  std::optional<msg::PointStamped> way_point;
  bool goal_reached = false;
  std::string planner;
  std::string reason;
  double planning_ms = 0;
};

// ROS 1 as the bridge's transport (roscpp): topics relative to the node's namespace, the seed and
// budget as parameters ssrzson_ros reads at the instruction.
class Ros1Link final : public RobotLink {
 public:
  Ros1Link(const BridgeOptions& options, const eval::Episode& episode, std::vector<std::string> class_names)
      : options_(options), episode_(episode), class_names_(std::move(class_names)) {
    odometry_pub_ = nh_.advertise<msg::Odometry>("state_estimation_at_scan", 5);
    scan_pub_ = nh_.advertise<msg::PointCloud2>("registered_scan", 5);
    detections_pub_ = nh_.advertise<msg::Detection3DArray>("object_detections", 5);
    instruction_pub_ = nh_.advertise<msg::String>("ssr/instruction", 1, true);
    command_sub_ = nh_.subscribe("ssr/command", 10, &Ros1Link::on_command, this);
    way_point_sub_ = nh_.subscribe("way_point", 5, &Ros1Link::on_way_point, this);
    goal_reached_sub_ = nh_.subscribe("ssr/goal_reached", 5, &Ros1Link::on_goal_reached, this);
    if (!options_.record.empty()) recorder_ = std::make_unique<BagRecorder>(options_.record);
  }

  void start(const eval::Episode&, std::uint64_t planner_seed, const planning::EpisodeBudget& budget) override {
    ros::param::set("/ssr/seed", std::to_string(planner_seed));
    ros::param::set("/ssr/budget_cycles", budget.cycles);
    ros::param::set("/ssr/budget_seconds", budget.seconds);
    const auto start = Clock::now();
    auto connected = [&] {
      return odometry_pub_.getNumSubscribers() > 0 && scan_pub_.getNumSubscribers() > 0 &&
             detections_pub_.getNumSubscribers() > 0 && instruction_pub_.getNumSubscribers() > 0 &&
             command_sub_.getNumPublishers() > 0;
    };
    while (!connected()) {
      if (!ros::ok()) throw Error("interrupted while waiting for ssrzson_ros");
      if (seconds_since(start) > options_.connect_timeout_s) {
        throw Error("no ssrzson_ros connected within " +
                    std::to_string(options_.connect_timeout_s) +
                    " s (is it running against the same ROS_MASTER_URI?)");
      }
      ros::spinOnce();
      ros::WallDuration(0.01).sleep();
    }
    msg::String instruction;
    instruction.data = msg::text(episode_.instruction);
    instruction_pub_.publish(instruction);
    // Bag time before the first step (stamped 1 s), so a replay starts the episode first.
    if (recorder_) recorder_->write("ssr/instruction", ros::Time(0, 500000000), instruction);
  }

  void publish(const Observation& obs, const Stamp& step) override {
    const ros::Time stamp = ros_time(step);
    const auto odometry =
        make_odometry(obs.pose, obs.lidar_origin.z, options_.world_frame, "sensor", stamp);
    int unknown = 0;
    const auto detections =
        make_detections(obs.detections, class_names_, options_.world_frame, stamp, unknown);
    if (unknown > 0) {
      ROS_WARN_THROTTLE(
          10.0, "ssrzson_sim_ros: %d detections of categories the planner has no class id for",
          unknown);
    }
    const auto scan = make_cloud(obs.lidar_world, options_.world_frame, stamp);
    odometry_pub_.publish(odometry);
    detections_pub_.publish(detections);
    scan_pub_.publish(scan);
    if (recorder_) {
      recorder_->write("state_estimation_at_scan", stamp, odometry);
      recorder_->write("object_detections", stamp, detections);
      recorder_->write("registered_scan", stamp, scan);
    }
  }

  std::optional<PlannerAnswer> poll_answer(const Stamp& step, bool& without_episode) override {
    ros::WallDuration(0.0005).sleep();
    ros::spinOnce();
    if (!ros::ok()) throw Error("interrupted while waiting for the planner");
    const auto it = answers_.commands.find(ros_time(step));
    if (it == answers_.commands.end()) return std::nullopt;
    if (std::string_view(it->second.instruction) != episode_.instruction || it->second.goal_category.empty()) {
      without_episode = true;
      return std::nullopt;
    }
    const msg::PlannerCommand& m = it->second;
    PlannerAnswer answer;
    for (const auto& p : m.path) answer.command.path.push_back({p.x, p.y});
    answer.command.stop = m.stop;
    answer.command.reason = msg::str(m.reason);
    if (m.has_heading) answer.command.heading = m.heading;
    answer.planner = msg::str(m.planner);
    answer.planning_ms = m.planning_ms;
    answers_.commands.erase(answers_.commands.begin(), std::next(it));
    return answer;
  }

  void resend(const Observation& obs, const Stamp& step, bool) override {
    answers_.commands.erase(ros_time(step));
    publish(obs, step);
  }

  std::string no_answer(const Stamp& step, double timeout_s) const override {
    return "ssrzson_ros gave no ssr/command for step at t=" + std::to_string(ros_time(step).toSec()) + " within " +
           std::to_string(timeout_s) + " s (is it running with _lockstep:=true?)";
  }

  // The robot heads for the newest /way_point; a stop once ssr/goal_reached is true.
  PlannerAnswer follow_way_point(double seconds) override {
    ros::WallDuration(seconds).sleep();
    ros::spinOnce();
    PlannerAnswer answer;
    answer.command.stop = answers_.goal_reached;
    answer.command.reason = answers_.reason;
    if (answers_.way_point) answer.command.path.push_back({answers_.way_point->point.x, answers_.way_point->point.y});
    answer.planner = answers_.planner;
    answer.planning_ms = answers_.planning_ms;
    return answer;
  }

  void warn(const std::string& text) override { ROS_WARN("ssrzson_sim_ros: %s", text.c_str()); }

 private:
  void on_command(const boost::shared_ptr<const msg::PlannerCommand>& msg) {
    if (options_.lockstep) answers_.commands[msg->header.stamp] = *msg;
    answers_.reason = msg::str(msg->reason);
    answers_.planning_ms = msg->planning_ms;
    answers_.planner = msg::str(msg->planner);
  }
  void on_way_point(const boost::shared_ptr<const msg::PointStamped>& msg) {
    answers_.way_point = *msg;
  }
  void on_goal_reached(const boost::shared_ptr<const msg::Bool>& msg) {
    answers_.goal_reached = msg->data;
  }

  const BridgeOptions& options_;
  const eval::Episode& episode_;
  std::vector<std::string> class_names_;
  ros::NodeHandle nh_;
  ros::Publisher odometry_pub_, scan_pub_, detections_pub_, instruction_pub_;
  ros::Subscriber command_sub_, way_point_sub_, goal_reached_sub_;
  std::unique_ptr<BagRecorder> recorder_;
  PlannerAnswers answers_;
};

}  // namespace

eval::EpisodeRun run_ros1_bridge(const BridgeOptions& options) {
  return run_bridge(options, [&](const eval::Episode& episode, const std::vector<std::string>& class_names) {
    return std::make_unique<Ros1Link>(options, episode, class_names);
  });
}

}  // namespace ssr::rosio
