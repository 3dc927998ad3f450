// SPDX-License-Identifier: Apache-2.0
#include "node_core.hpp"

#include <cmath>
#include <cstdio>

#include "ssr/core/error.hpp"
#include "ssr/mapping/occupancy_grid.hpp"

namespace ssr::rosio {
namespace {

constexpr double kWarnPeriodS = 10.0;  // a recurring bad input warns once per period, with the count

std::string number(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.2f", v);
  return text;
}

/// Terrain obstacles are added as lidar hits just under the top of the planner's obstacle band:
/// a hit there is not contradicted by lidar rays crossing the cell lower down.
double terrain_obstacle_z(const YAML::Node& planner_config) {
  mapping::OccupancyOptions o;
  if (planner_config.IsMap() && planner_config["occupancy"].IsMap()) {
    const YAML::Node occupancy = planner_config["occupancy"];
    if (occupancy["floor_z"]) o.floor_z = occupancy["floor_z"].as<double>();
    if (occupancy["obstacle_min_z"]) o.obstacle_min_z = occupancy["obstacle_min_z"].as<double>();
    if (occupancy["obstacle_max_z"]) o.obstacle_max_z = occupancy["obstacle_max_z"].as<double>();
  }
  const double band = o.obstacle_max_z - o.obstacle_min_z;
  return o.floor_z + o.obstacle_min_z + std::max(0.5 * band, band - 0.05);
}

}  // namespace

std::string format_cycle(const Stamp& stamp, bool stop, const std::vector<Vec2>& path,
                         const std::string& reason) {
  char text[64];
  std::snprintf(text, sizeof text, "t=%lld.%09u stop=%d path=", static_cast<long long>(stamp.sec),
                stamp.nsec, stop ? 1 : 0);
  std::string line = text;
  for (std::size_t i = 0; i < path.size(); ++i) {
    std::snprintf(text, sizeof text, "%s%.17g,%.17g", i ? ";" : "", path[i].x, path[i].y);
    line += text;
  }
  return line + " reason=" + reason;
}

NodeCore::NodeCore(NodeSettings settings, NodeOutput& out, std::function<std::uint64_t()> seed)
    : settings_(std::move(settings)), out_(out), seed_(std::move(seed)) {
  check_node_settings(settings_);
  reasoner_ = reasoning::make_reasoner(settings_.reasoning);
  if (settings_.class_names.empty()) settings_.class_names = reasoner_->known_categories();
  planning::make_policy(settings_.planner,
                        {settings_.planner_config, reasoner_, 0, settings_.sensor});  // fail fast on a bad config
  terrain_z_ = terrain_obstacle_z(settings_.planner_config);
}

void NodeCore::drop(const std::string& kind, const std::string& what, std::int64_t n) {
  const std::int64_t total = dropped_[kind] += n;
  const auto now = std::chrono::steady_clock::now();
  const auto last = last_warned_.find(kind);
  if (last != last_warned_.end() &&
      std::chrono::duration<double>(now - last->second).count() < kWarnPeriodS)
    return;
  last_warned_[kind] = now;
  out_.warn("dropped " + what + "; " + std::to_string(total) + " " + kind + " so far");
}

bool NodeCore::in_world_frame(std::string_view frame, const char* topic) {
  if (frame == settings_.world_frame) return true;
  drop("wrong_frame", std::string("a ") + topic + " message in frame '" + std::string(frame) +
                          "' (expected '" + settings_.world_frame + "')");
  return false;
}

void NodeCore::on_odometry(std::string_view frame, const Stamp& stamp, const Vec3& position,
                           const Quaternion& orientation) {
  if (!in_world_frame(frame, "odometry")) return;
  Pose2 pose;
  Vec3 p;
  if (!read_odometry(position, orientation, pose, p)) {
    drop("nan_pose", "odometry with a non-finite pose or non-unit quaternion");
    return;
  }
  odometry_stamp_ = stamp;
  pose_ = pose;
  position_ = p;
  if (settings_.lockstep) try_lockstep_cycle();
}

void NodeCore::on_scan(std::string_view frame, const Stamp& stamp, const CloudView& cloud) {
  if (!in_world_frame(frame, "registered_scan")) return;
  if (cloud.points() > settings_.max_scan_points) {
    drop("large_cloud", "a point cloud of " + std::to_string(cloud.points()) +
                            " points (max_scan_points is " +
                            std::to_string(settings_.max_scan_points) + ")");
    return;
  }
  Scan scan;
  scan.stamp = stamp.is_zero() ? out_.now() : stamp;
  std::string why;
  if (!read_cloud(cloud, scan.points, why)) {
    drop("bad_cloud", "a malformed point cloud (" + why + ")");
    return;
  }
  if (scan.points.empty()) {
    drop("empty_cloud", "an empty point cloud");
    return;
  }
  scan_ = std::move(scan);
  if (settings_.lockstep) try_lockstep_cycle();
}

void NodeCore::on_detections(std::string_view frame, const Stamp& stamp,
                             std::span<const DetectionView> detections) {
  if (!in_world_frame(frame, "object_detections")) return;
  const auto readout = read_detections(detections, settings_.class_names);
  if (readout.unknown_class > 0) {
    drop("unknown_class",
         "detections whose class id names no category of class_names (" +
             std::to_string(settings_.class_names.size()) + " names)",
         readout.unknown_class);
  }
  if (readout.malformed > 0)
    drop("no_hypothesis", "detections without hypotheses", readout.malformed);
  if (settings_.lockstep) detections_.clear();  // one message per step; a re-sent step replaces it
  detections_.insert(detections_.end(), readout.detections.begin(), readout.detections.end());
  detections_stamp_ = stamp;
  if (settings_.lockstep) try_lockstep_cycle();
}

void NodeCore::on_terrain(std::string_view frame, const CloudView& cloud) {
  if (!in_world_frame(frame, "terrain_map")) return;
  if (cloud.points() > settings_.max_scan_points) {
    drop("large_cloud", "a terrain map of " + std::to_string(cloud.points()) + " points");
    return;
  }
  std::vector<Vec2> cells;
  std::string why;
  if (!read_untraversable(cloud, settings_.terrain_threshold, cells, why)) {
    drop("bad_terrain_map", "a malformed terrain map (" + why + ")");
    return;
  }
  untraversable_ = std::move(cells);
}

void NodeCore::on_instruction(const std::string& instruction) {
  policy_.reset();
  episode_start_.reset();
  last_planned_.reset();
  goal_ = Goal{"", instruction};
  const Stamp now = out_.now();
  if (instruction.empty()) {
    drop("empty_instruction", "an empty instruction (the episode is cancelled)");
    idle_reason_ = "instruction cancelled (empty)";
    hold(now, "idle", idle_reason_);
    return;
  }
  try {
    goal_ = reasoner_->parse(instruction);
    goal_.raw_instruction = instruction;
    episode_seed_ = seed_();
  } catch (const Error& e) {
    out_.warn("instruction \"" + instruction + "\" not usable: " + e.what());
    idle_reason_ = "instruction names no known object";
    hold(now, "idle", idle_reason_);
    return;
  }
  if (!start_policy()) return;
  out_.info("new episode: \"" + instruction + "\" -> " + goal_.category);
  out_.status(status_text("start", "new instruction"));
}

bool NodeCore::start_policy() {
  try {
    policy_ = planning::make_policy(settings_.planner,
                                    {settings_.planner_config, reasoner_, episode_seed_, settings_.sensor, budget_});
    policy_->reset(goal_);
    return true;
  } catch (const Error& e) {
    policy_.reset();
    out_.warn(std::string("the planner could not start: ") + e.what());
    idle_reason_ = std::string("planner could not start: ") + e.what();
    hold(out_.now(), "idle", idle_reason_);
    return false;
  }
}

void NodeCore::on_timer() {
  if (cycle_ready()) run_cycle();
}

void NodeCore::try_lockstep_cycle() {
  if (!scan_ || !odometry_stamp_ || !detections_stamp_) return;
  const Stamp stamp = scan_->stamp;
  if (*odometry_stamp_ != stamp || *detections_stamp_ != stamp) return;
  if (last_planned_ && stamp <= *last_planned_) return;  // a repeat of a cycle already planned
  run_cycle();
}

void NodeCore::run_cycle() {
  const Stamp stamp = scan_->stamp;
  if (!policy_) {
    hold(stamp, "idle", idle_reason_);
    scan_.reset();
    detections_.clear();
    return;
  }
  if (last_planned_ && stamp < *last_planned_) {
    drop("time_backwards", "a scan older than the last one planned on");
    scan_.reset();
    return;
  }
  if (!episode_start_) episode_start_ = stamp;
  Observation obs;
  obs.time = stamp.seconds() - episode_start_->seconds();
  obs.pose = pose_;
  const Vec3& o = settings_.lidar_offset;
  const double c = std::cos(pose_.yaw);
  const double s = std::sin(pose_.yaw);
  obs.lidar_origin = {position_.x + o.x * c - o.y * s, position_.y + o.x * s + o.y * c,
                      position_.z + o.z};
  for (const Vec2& cell : untraversable_) scan_->points.push_back({cell.x, cell.y, terrain_z_});
  obs.lidar_world = std::move(scan_->points);
  obs.detections = std::move(detections_);
  scan_.reset();
  detections_.clear();
  last_planned_ = stamp;

  Command command;
  const auto t0 = std::chrono::steady_clock::now();
  try {
    command = policy_->step(obs);
  } catch (const std::exception& e) {
    // A pose beyond the map's size limit (a 1 km odometry jump) or any other refusal: the
    // observation is dropped and the map starts again around the robot, same goal and seed.
    drop("refused_pose", "the observation at (" + number(pose_.x) + ", " + number(pose_.y) +
                             "): the planner refused it (" + e.what() +
                             "); the map restarts around the robot");
    episode_start_.reset();
    if (start_policy()) hold(stamp, "recentred", std::string("planner refused the pose: ") + e.what());
    return;
  }
  const double ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  publish_cycle(stamp, obs, command, ms);
}

std::string NodeCore::status_text(const std::string& mode, const std::string& reason,
                                  const std::string& notes) const {
  std::string text = "mode: " + mode +
                     "; goal: " + (goal_.category.empty() ? "-" : goal_.category) +
                     "; reason: " + reason + notes;
  if (!dropped_.empty()) {
    text += "; dropped:";
    for (const auto& [kind, n] : dropped_) text += " " + kind + "=" + std::to_string(n);
  }
  return text;
}

Vec3 NodeCore::way_point_at(const Vec2& target) const {
  const Vec2 p = settings_.geofence
                     ? settings_.geofence->keep_inside(pose_.position(), target)
                     : target;
  return {p.x, p.y, position_.z};
}

CommandReport NodeCore::report_of(const Stamp& stamp, const std::string& mode) const {
  CommandReport report;
  report.stamp = stamp;
  report.planner = settings_.planner;
  report.instruction = goal_.raw_instruction;
  report.mode = mode;
  return report;
}

void NodeCore::hold(const Stamp& stamp, const std::string& mode, const std::string& why) {
  CommandReport report = report_of(stamp, mode);
  report.reason = why;
  out_.command(report);
  // Without a target the robot holds where it is (the follower would keep driving to the last
  // way point otherwise). Before the first pose there is nothing to hold at.
  if (odometry_stamp_) out_.way_point(out_.now(), way_point_at(pose_.position()));
  out_.goal_reached(false);
  out_.status(status_text(mode, why, odometry_stamp_ ? "; holding position" : ""));
}

void NodeCore::publish_cycle(const Stamp& stamp, const Observation& obs, const Command& command,
                             double ms) {
  const planning::PlannerSnapshot snapshot = policy_->snapshot();
  const std::string mode = command.stop ? "done" : (snapshot.mode.empty() ? "plan" : snapshot.mode);

  CommandReport report = report_of(stamp, mode);
  report.goal_category = goal_.category;
  report.path = command.path;
  report.stop = command.stop;
  report.reason = command.reason;
  report.planning_ms = ms;
  report.heading = command.heading;
  out_.command(report);
  out_.path(stamp, command.path);
  if (cycle_log_) cycle_log_->push_back(format_cycle(stamp, command.stop, command.path, command.reason));

  // The waypoint follower holds position on a stop or an empty path (a held cycle).
  const Vec2 target = command.stop
                          ? obs.pose.position()
                          : lookahead_point(obs.pose.position(), command.path, settings_.lookahead);
  const Vec3 way_point = way_point_at(target);
  out_.way_point(out_.now(), way_point);
  if (command.heading && !command.stop) {
    const Vec2 end = command.path.empty() ? obs.pose.position() : command.path.back();
    out_.way_pose(out_.now(), way_point_at(end), *command.heading);
  }
  out_.goal_reached(command.stop);
  out_.runtime(ms / 1000.0);
  std::string notes;
  if (command.stop || command.path.empty()) notes += "; holding position";
  if (way_point.x != target.x || way_point.y != target.y) notes += "; way point kept inside the geofence";
  out_.status(status_text(mode, command.reason, notes));
  if (out_.markers_wanted()) out_.markers(snapshot_layers(snapshot), stamp);
}

}  // namespace ssr::rosio
