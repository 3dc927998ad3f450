// SPDX-License-Identifier: Apache-2.0
#include "ros2_link.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <map>
#include <optional>

#include "conversions.hpp"
#include "dds.hpp"
#include "messages.hpp"
#include "ssr/core/error.hpp"

namespace ssr::ros2 {
namespace {

using Clock = std::chrono::steady_clock;
constexpr double kSeedSettleS = 0.5;

double seconds_since(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

class Ros2Link final : public rosio::RobotLink {
 public:
  /// `latency_ms` collects, in lockstep, each step's wall time from publishing the scan to the
  /// node's answer, minus the answer's planning_ms: what the node and DDS add to planning.
  Ros2Link(const rosio::BridgeOptions& options, std::vector<std::string> class_names, std::vector<double>& latency_ms)
      : options_(options),
        class_names_(std::move(class_names)),
        latency_ms_(latency_ms),
        participant_("ssrzson_sim_ros2"),
        odometry_(participant_, "/state_estimation_at_scan", Qos::kDefault),
        scan_(participant_, "/registered_scan", Qos::kDefault),
        detections_(participant_, "/object_detections", Qos::kDefault),
        instruction_(participant_, "/ssr/instruction", Qos::kDefault),
        seed_(participant_, "/ssr/seed", Qos::kLatched),
        command_(participant_, "/ssr/command", Qos::kDefault, mailbox_,
                 [this](const msg::PlannerCommand& m) {
                   if (options_.lockstep) commands_[stamp_of(m.header().stamp())] = m;
                   planner_ = m.planner();
                   reason_ = m.reason();
                   planning_ms_ = m.planning_ms();
                 }),
        way_point_(participant_, "/way_point", Qos::kDefault, mailbox_,
                   [this](const msg::PointStamped& m) { way_point_xy_ = Vec2{m.point().x(), m.point().y()}; }),
        goal_reached_(participant_, "/ssr/goal_reached", Qos::kLatched, mailbox_,
                      [this](const msg::Bool& m) { goal_reached_flag_ = m.data(); }) {}

  ~Ros2Link() override { participant_.close(); }  // no listener may run on a destroyed member

  void start(const eval::Episode& episode, std::uint64_t planner_seed,
             const planning::EpisodeBudget& budget) override {
    instruction_text_ = episode.instruction;
    msg::String seed;
    seed.data(std::to_string(planner_seed));
    seed_.write(seed);
    std::fprintf(stderr,
                 "[INFO] ssrzson_sim_ros2: planner seed %llu on /ssr/seed; the budget `ssrzson run` tells its "
                 "planner is budget_cycles:=%d budget_seconds:=%g (parameters of ssrzson_ros2)\n",
                 static_cast<unsigned long long>(planner_seed), budget.cycles, budget.seconds);
    const auto begin = Clock::now();
    // The seed too: it must be there (transient local) before the instruction starts the episode.
    while (!(odometry_.matched() && scan_.matched() && detections_.matched() && instruction_.matched() &&
             seed_.matched() && command_.writers() > 0)) {
      if (seconds_since(begin) > options_.connect_timeout_s) {
        throw Error("no ssrzson_ros2 matched within " + std::to_string(options_.connect_timeout_s) +
                    " s (is it running on the same ROS_DOMAIN_ID?)");
      }
      spin(0.01);
    }
    // The node takes the seed it has when the instruction starts the episode; matching says the
    // seed's writer found the reader, not that the sample is there yet. Half a second is ample on
    // one machine and costs one step of simulated time at most.
    spin(kSeedSettleS);
    msg::String instruction;
    instruction.data(episode.instruction);
    instruction_.write(instruction);
  }

  void publish(const Observation& obs, const rosio::Stamp& stamp) override {
    int unknown = 0;
    odometry_.write(make_odometry(obs.pose, obs.lidar_origin.z, options_.world_frame, "sensor", stamp));
    detections_.write(make_detections(obs.detections, class_names_, options_.world_frame, stamp, unknown));
    scan_.write(make_cloud(obs.lidar_world, options_.world_frame, stamp));
    scan_written_ = Clock::now();
    if (unknown > 0 && !warned_unknown_) {
      warn(std::to_string(unknown) + " detections of categories the planner has no class id for");
      warned_unknown_ = true;
    }
  }

  std::optional<rosio::PlannerAnswer> poll_answer(const rosio::Stamp& stamp, bool& without_episode) override {
    spin(0.0005);
    const auto it = commands_.find(stamp);
    if (it == commands_.end()) return std::nullopt;
    if (it->second.instruction() != instruction_text_ || it->second.goal_category().empty()) {
      without_episode = true;
      return std::nullopt;
    }
    const msg::PlannerCommand& m = it->second;
    rosio::PlannerAnswer answer;
    for (const auto& p : m.path()) answer.command.path.push_back({p.x(), p.y()});
    answer.command.stop = m.stop();
    answer.command.reason = m.reason();
    if (m.has_heading()) answer.command.heading = m.heading();
    answer.planner = m.planner();
    answer.planning_ms = m.planning_ms();
    commands_.erase(commands_.begin(), std::next(it));
    latency_ms_.push_back(1e3 * seconds_since(scan_written_) - answer.planning_ms);
    return answer;
  }

  void resend(const Observation& obs, const rosio::Stamp& stamp, bool after_silence) override {
    commands_.erase(stamp);
    if (after_silence) {  // maybe the instruction was lost while matching
      msg::String instruction;
      instruction.data(instruction_text_);
      instruction_.write(instruction);
    }
    publish(obs, stamp);
  }

  std::string no_answer(const rosio::Stamp& stamp, double timeout_s) const override {
    return "ssrzson_ros2 gave no /ssr/command for the step at t=" + std::to_string(stamp.seconds()) + " within " +
           std::to_string(timeout_s) + " s (is it running with -p lockstep:=true?)";
  }

  rosio::PlannerAnswer follow_way_point(double seconds) override {
    spin(seconds);
    rosio::PlannerAnswer answer;
    answer.command.stop = goal_reached_flag_;
    answer.command.reason = reason_;
    if (way_point_xy_) answer.command.path.push_back(*way_point_xy_);
    answer.planner = planner_;
    answer.planning_ms = planning_ms_;
    return answer;
  }

  void warn(const std::string& text) override { std::fprintf(stderr, "[WARN] ssrzson_sim_ros2: %s\n", text.c_str()); }

 private:
  // Runs the DDS listeners' work for `seconds` of wall time.
  void spin(double seconds) {
    const auto end = Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(seconds));
    do {
      mailbox_.run_until(end);
    } while (Clock::now() < end);
  }

  const rosio::BridgeOptions& options_;
  std::vector<std::string> class_names_;
  std::vector<double>& latency_ms_;
  Clock::time_point scan_written_;
  std::string instruction_text_;
  Mailbox mailbox_;
  Participant participant_;
  Writer<msg::Odometry, msg::OdometryType> odometry_;
  Writer<msg::PointCloud2, msg::PointCloud2Type> scan_;
  Writer<msg::Detection3DArray, msg::Detection3DArrayType> detections_;
  Writer<msg::String, msg::StringType> instruction_;
  Writer<msg::String, msg::StringType> seed_;
  std::map<rosio::Stamp, msg::PlannerCommand> commands_;  ///< lockstep: by the stamp they answer
  std::string planner_, reason_;
  double planning_ms_ = 0;
  std::optional<Vec2> way_point_xy_;
  bool goal_reached_flag_ = false;
  bool warned_unknown_ = false;
  Reader<msg::PlannerCommand, msg::PlannerCommandType> command_;
  Reader<msg::PointStamped, msg::PointStampedType> way_point_;
  Reader<msg::Bool, msg::BoolType> goal_reached_;
};

}  // namespace

eval::EpisodeRun run_ros2_bridge(const rosio::BridgeOptions& options) {
  if (!options.record.empty()) throw Error("--record: rosbag recording is ROS 1 only (ssrzson_sim_ros)");
  std::vector<double> latency_ms;
  auto run = rosio::run_bridge(options, [&](const eval::Episode&, const std::vector<std::string>& class_names) {
    return std::make_unique<Ros2Link>(options, class_names, latency_ms);
  });
  if (!latency_ms.empty()) {
    std::sort(latency_ms.begin(), latency_ms.end());
    auto at = [&](double q) { return latency_ms[static_cast<std::size_t>(q * (latency_ms.size() - 1))]; };
    std::fprintf(stderr,
                 "[INFO] ssrzson_sim_ros2: the node's latency beyond planning (scan written to /ssr/command read), "
                 "%zu steps: p50 %.2f ms, p95 %.2f ms, max %.2f ms\n",
                 latency_ms.size(), at(0.5), at(0.95), latency_ms.back());
  }
  return run;
}

}  // namespace ssr::ros2
