// SPDX-License-Identifier: Apache-2.0
#pragma once
// The planner node without its transport: everything ssrzson_ros (ROS 1) and ssrzson_ros2 (ROS 2
// over DDS) do between receiving a message and publishing one. It turns inputs into an
// ssr::Observation, calls the same Policy as `ssrzson run` (planning::make_policy) and turns the
// Command back into outputs through a NodeOutput. It holds no planner logic: validation, the
// look-ahead point, and failing safe (a way point at the robot whenever there is no target, the
// geofence, terrain obstacles, recovery from a pose the planner refuses).
// Not thread-safe: a front end calls it from one thread.
#include <chrono>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "marker_layers.hpp"
#include "node_inputs.hpp"
#include "node_settings.hpp"
#include "ssr/planning/policy.hpp"

namespace ssr::rosio {

/// One cycle's answer as ssrzson_msgs/PlannerCommand carries it.
struct CommandReport {
  Stamp stamp;  ///< of the scan planned on
  std::string planner, instruction, goal_category;
  std::vector<Vec2> path;
  bool stop = false;
  std::string reason, mode;
  double planning_ms = 0;
  std::optional<double> heading;  ///< Command::heading
};

/// What a front end publishes; NodeCore calls these.
class NodeOutput {
 public:
  virtual ~NodeOutput() = default;
  virtual Stamp now() = 0;
  virtual void way_point(const Stamp& stamp, const Vec3& point) = 0;
  /// Where the path ends and the heading (yaw, rad) to face there (Command::heading: a viewpoint
  /// chosen for one direction of a narrow camera). Only on cycles whose command has a heading.
  virtual void way_pose(const Stamp& stamp, const Vec3& point, double yaw) = 0;
  virtual void path(const Stamp& stamp, const std::vector<Vec2>& path) = 0;
  virtual void goal_reached(bool reached) = 0;
  virtual void runtime(double seconds) = 0;
  virtual void status(const std::string& text) = 0;
  virtual void command(const CommandReport& report) = 0;
  virtual bool markers_wanted() = 0;
  virtual void markers(const std::vector<MarkerLayer>& layers, const Stamp& stamp) = 0;
  virtual void info(const std::string& text) = 0;
  virtual void warn(const std::string& text) = 0;
};

/// One planner cycle as a line of text, exact to the last bit (%.17g): "t=SEC.NSEC stop=0
/// path=x,y;x,y reason=...". Bag replays print these so a replay can be compared with a live run.
std::string format_cycle(const Stamp& stamp, bool stop, const std::vector<Vec2>& path,
                         const std::string& reason);

class NodeCore {
 public:
  /// Builds the reasoner and checks that the planner can be made (throws ssr::Error otherwise).
  /// `seed` gives the episode seed when an instruction arrives (it may throw ssr::Error).
  NodeCore(NodeSettings settings, NodeOutput& out, std::function<std::uint64_t()> seed);

  const NodeSettings& settings() const { return settings_; }
  /// Messages dropped so far, by kind ("nan_pose", "empty_cloud", "wrong_frame", ...).
  const std::map<std::string, std::int64_t>& dropped() const { return dropped_; }

  void on_odometry(std::string_view frame, const Stamp& stamp, const Vec3& position,
                   const Quaternion& orientation);
  /// A zero stamp is replaced by `NodeOutput::now()`.
  void on_scan(std::string_view frame, const Stamp& stamp, const CloudView& cloud);
  void on_detections(std::string_view frame, const Stamp& stamp,
                     std::span<const DetectionView> detections);
  /// Each instruction starts a new episode; an empty one cancels the current one.
  void on_instruction(const std::string& instruction);
  /// TARE's /terrain_map: replaces the untraversable cells added to every following scan.
  void on_terrain(std::string_view frame, const CloudView& cloud);
  /// Without lockstep: a cycle on the newest scan, if there is one and a pose.
  void on_timer();

  /// For bag replays: whether a cycle could run now, and the cycle (both without lockstep).
  bool cycle_ready() const { return scan_ && odometry_stamp_; }
  void run_cycle();
  /// During a replay: where each cycle's format_cycle() line goes (nullptr: nowhere).
  void log_cycles(std::vector<std::string>* lines) { cycle_log_ = lines; }
  /// Counts a dropped message of `kind` and warns (at most every 10 s per kind) with `what`.
  void drop(const std::string& kind, const std::string& what, std::int64_t n = 1);

  /// The budget the next episode's planner is told (PolicyContext::budget; none by default).
  void set_budget(const planning::EpisodeBudget& budget) { budget_ = budget; }

 private:
  struct Scan {
    Stamp stamp;
    PointCloud points;
  };

  bool in_world_frame(std::string_view frame, const char* topic);
  void try_lockstep_cycle();
  bool start_policy();
  /// No target: a way point at the robot, an idle ssr/command and the reason on ssr/status.
  void hold(const Stamp& stamp, const std::string& mode, const std::string& why);
  void publish_cycle(const Stamp& stamp, const Observation& obs, const Command& command,
                     double ms);
  Vec3 way_point_at(const Vec2& target) const;
  CommandReport report_of(const Stamp& stamp, const std::string& mode) const;
  /// "mode: M; goal: G; reason: R<notes>; dropped: kind=n ..." (the counts last, for parsers).
  std::string status_text(const std::string& mode, const std::string& reason,
                          const std::string& notes = "") const;

  NodeSettings settings_;
  NodeOutput& out_;
  std::function<std::uint64_t()> seed_;
  std::shared_ptr<reasoning::Reasoner> reasoner_;
  std::unique_ptr<planning::Policy> policy_;
  std::uint64_t episode_seed_ = 0;
  planning::EpisodeBudget budget_{};
  Goal goal_;
  std::string idle_reason_ = "waiting for an instruction on ssr/instruction";  ///< without a policy
  double terrain_z_ = 1.0;  ///< height of injected terrain obstacles (inside the obstacle band)

  std::optional<Stamp> odometry_stamp_;  ///< of the newest valid odometry
  Pose2 pose_;
  Vec3 position_;
  std::optional<Scan> scan_;               ///< newest valid scan not yet planned on
  std::vector<Detection> detections_;      ///< gathered since the last cycle
  std::optional<Stamp> detections_stamp_;  ///< lockstep: stamp of the gathered detections
  std::optional<Stamp> episode_start_;     ///< stamp of the episode's first cycle
  std::optional<Stamp> last_planned_;      ///< stamp of the last cycle's scan
  std::vector<Vec2> untraversable_;        ///< from the newest terrain map
  std::map<std::string, std::int64_t> dropped_;
  std::map<std::string, std::chrono::steady_clock::time_point> last_warned_;
  std::vector<std::string>* cycle_log_ = nullptr;
};

}  // namespace ssr::rosio
