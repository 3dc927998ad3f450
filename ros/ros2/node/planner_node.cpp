// SPDX-License-Identifier: Apache-2.0
#include "planner_node.hpp"

#include <chrono>
#include <cstdio>

#include "conversions.hpp"
#include "ssr/core/error.hpp"

namespace ssr::ros2 {
namespace {

using Clock = std::chrono::steady_clock;

msg::Bool bool_msg(bool value) {
  msg::Bool m;
  m.data(value);
  return m;
}

msg::ColorRGBA colour(const rosio::Rgba& c) {
  msg::ColorRGBA out;
  out.r(c.r);
  out.g(c.g);
  out.b(c.b);
  out.a(c.a);
  return out;
}

msg::Point point(double x, double y, double z) {
  msg::Point p;
  p.x(x);
  p.y(y);
  p.z(z);
  return p;
}

}  // namespace

PlannerNode::PlannerNode(Ros2Settings settings)
    : settings_(std::move(settings)),
      core_(settings_.node, *this,
            [this]() -> std::uint64_t {
              if (settings_.seed) return *settings_.seed;
              return seed_from_topic_.value_or(0);
            }),
      participant_("ssrzson_ros2"),
      way_point_(participant_, settings_.topics.way_point, Qos::kDefault),
      way_pose_(participant_, settings_.topics.way_pose, Qos::kDefault),
      path_(participant_, settings_.topics.path, Qos::kDefault),
      goal_reached_(participant_, settings_.topics.goal_reached, Qos::kLatched),
      finish_(participant_, settings_.topics.finish, Qos::kLatched),
      runtime_(participant_, settings_.topics.runtime, Qos::kDefault),
      status_(participant_, settings_.topics.status, Qos::kLatched),
      markers_(participant_, settings_.topics.markers, Qos::kDefault),
      command_(participant_, settings_.topics.command, Qos::kDefault),
      odometry_(participant_, settings_.topics.odometry, Qos::kDefault, mailbox_,
                [this](const msg::Odometry& m) {
                  const auto& p = m.pose().pose().position();
                  const auto& o = m.pose().pose().orientation();
                  core_.on_odometry(m.header().frame_id(), stamp_of(m.header().stamp()),
                                    {p.x(), p.y(), p.z()}, {o.x(), o.y(), o.z(), o.w()});
                }),
      scan_(participant_, settings_.topics.scan, settings_.scan_qos, mailbox_,
            [this](const msg::PointCloud2& m) {
              core_.on_scan(m.header().frame_id(), stamp_of(m.header().stamp()), cloud_view(m));
            }),
      detections_(participant_, settings_.topics.detections, Qos::kDefault, mailbox_,
                  [this](const msg::Detection3DArray& m) {
                    core_.on_detections(m.header().frame_id(), stamp_of(m.header().stamp()),
                                        detection_views(m));
                  }),
      instruction_(participant_, settings_.topics.instruction, Qos::kDefault, mailbox_,
                   [this](const msg::String& m) { core_.on_instruction(m.data()); }),
      seed_(participant_, settings_.topics.seed, Qos::kLatched, mailbox_,
            [this](const msg::String& m) {
              try {
                std::size_t used = 0;
                const std::uint64_t seed = std::stoull(m.data(), &used);
                if (used == m.data().size()) {
                  seed_from_topic_ = seed;
                  return;
                }
              } catch (const std::exception&) {
              }
              core_.drop("bad_seed", "a seed that is not an unsigned integer");
            }),
      terrain_(participant_, settings_.topics.terrain, settings_.scan_qos, mailbox_,
               [this](const msg::PointCloud2& m) {
                 core_.on_terrain(m.header().frame_id(), cloud_view(m));
               }) {
  core_.set_budget(settings_.budget);
  const rosio::NodeSettings& s = core_.settings();
  info("planner '" + s.planner + "', " + std::to_string(s.class_names.size()) +
       " class names, world frame '" + s.world_frame + "', ROS_DOMAIN_ID " +
       std::to_string(ros_domain_id()) + (s.lockstep ? ", lockstep" : "") +
       (s.geofence ? ", geofence" : ""));
}

void PlannerNode::run() {
  const auto period = std::chrono::duration_cast<Clock::duration>(
      std::chrono::duration<double>(1.0 / core_.settings().cycle_hz));
  auto next = Clock::now() + period;
  for (;;) {
    if (!mailbox_.run_until(next)) return;
    if (Clock::now() < next) continue;
    next += period;
    if (Clock::now() > next) next = Clock::now() + period;  // a long cycle: no catch-up burst
    if (!core_.settings().lockstep) core_.on_timer();
  }
}

rosio::Stamp PlannerNode::now() {
  const auto ns = std::chrono::duration_cast<std::chrono::nanoseconds>(
                      std::chrono::system_clock::now().time_since_epoch())
                      .count();
  return {ns / 1'000'000'000, static_cast<std::uint32_t>(ns % 1'000'000'000)};
}

msg::Header PlannerNode::header(const rosio::Stamp& stamp) const {
  msg::Header h;
  h.stamp(time_of(stamp));
  h.frame_id(core_.settings().world_frame);
  return h;
}

void PlannerNode::way_point(const rosio::Stamp& stamp, const Vec3& p) {
  msg::PointStamped m;
  m.header(header(stamp));
  m.point(point(p.x, p.y, p.z));
  way_point_.write(m);
}

void PlannerNode::way_pose(const rosio::Stamp& stamp, const Vec3& p, double yaw) {
  msg::PoseStamped m;
  m.header(header(stamp));
  m.pose().position(point(p.x, p.y, p.z));
  const rosio::Quaternion q = rosio::quaternion_of_yaw(yaw);
  m.pose().orientation().x(q.x);
  m.pose().orientation().y(q.y);
  m.pose().orientation().z(q.z);
  m.pose().orientation().w(q.w);
  way_pose_.write(m);
}

void PlannerNode::path(const rosio::Stamp& stamp, const std::vector<Vec2>& path) {
  msg::Path m;
  m.header(header(stamp));
  for (const Vec2& p : path) {
    msg::PoseStamped pose;
    pose.header(m.header());
    pose.pose().position(point(p.x, p.y, 0));
    pose.pose().orientation().w(1);
    m.poses().push_back(pose);
  }
  path_.write(m);
}

void PlannerNode::goal_reached(bool reached) {
  goal_reached_.write(bool_msg(reached));
  finish_.write(bool_msg(reached));
}

void PlannerNode::runtime(double seconds) {
  msg::Float32 m;
  m.data(static_cast<float>(seconds));
  runtime_.write(m);
}

void PlannerNode::status(const std::string& text) {
  msg::String m;
  m.data(text);
  status_.write(m);
}

void PlannerNode::command(const rosio::CommandReport& r) {
  msg::PlannerCommand m;
  m.header(header(r.stamp));
  m.planner(r.planner);
  m.instruction(r.instruction);
  m.goal_category(r.goal_category);
  for (const Vec2& p : r.path) m.path().push_back(point(p.x, p.y, 0));
  m.stop(r.stop);
  m.reason(r.reason);
  m.mode(r.mode);
  m.planning_ms(r.planning_ms);
  m.has_heading(r.heading.has_value());
  m.heading(r.heading.value_or(0.0));
  command_.write(m);
}

bool PlannerNode::markers_wanted() { return markers_.matched(); }

void PlannerNode::markers(const std::vector<rosio::MarkerLayer>& layers,
                          const rosio::Stamp& stamp) {
  msg::MarkerArray out;
  msg::Marker clear;
  clear.header(header(stamp));
  clear.action(3);  // DELETEALL
  out.markers().push_back(clear);
  for (const rosio::MarkerLayer& layer : layers) {
    msg::Marker m;
    m.header(clear.header());
    m.ns(layer.ns);
    m.type(layer.type);
    m.action(0);  // ADD
    m.pose().orientation().w(1);
    m.scale().x(layer.scale.x);
    m.scale().y(layer.scale.y);
    m.scale().z(layer.scale.z);
    m.color(colour(layer.colour));
    for (const Vec3& p : layer.points) m.points().push_back(point(p.x, p.y, p.z));
    for (const rosio::Rgba& c : layer.colours) m.colors().push_back(colour(c));
    out.markers().push_back(m);
  }
  markers_.write(out);
}

void PlannerNode::info(const std::string& text) {
  std::fprintf(stderr, "[INFO] ssrzson_ros2: %s\n", text.c_str());
}

void PlannerNode::warn(const std::string& text) {
  std::fprintf(stderr, "[WARN] ssrzson_ros2: %s\n", text.c_str());
}

}  // namespace ssr::ros2
