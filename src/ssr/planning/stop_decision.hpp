// SPDX-License-Identifier: Apache-2.0
#pragma once
// The stop decision of every planner (docs/planner.md §Stop decision has the state diagram): when
// to stop at a target, when to look again, when to give up. Planners differ only in where they
// explore; each calls, per cycle:
//   observe()      after its map update: evidence for every candidate (target_evidence.hpp);
//   arrived()      a believed target within reach: stop (found);
//   stuck()        the one progress watchdog: no motion with a path -> a virtual obstacle ahead;
//   take_over()    with the cycle's distance field, before exploring: approach a believed target;
//                  with the budget about to run out, the best-supported candidate; a verification
//                  view of a doubtful candidate (under way, or within verify_distance);
//   last_resort()  when exploration has nowhere to go: verify any doubtful candidate, else look
//                  around (frontiers left but none reachable); then the planner's camera sweep;
//   final_command() nothing left: the best-supported candidate if it has support (else the best
//                  rejected one, rejected_min_belief), else give up: a stop anywhere cannot score
//                  less than giving up, and a target rejected on misses may be the goal.
// Beliefs: >= confirm_belief trusted; <= reject_belief rejected (remembered; trusted again only
// when new evidence lifts its log-odds reconsider_margin above where it was rejected); between:
// doubtful, worth a verification view (a cell within close_look_distance, from a viewing
// direction not seen yet, in line of sight), after which the candidate is trusted or rejected.
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "ssr/core/config.hpp"
#include "ssr/core/types.hpp"
#include "ssr/mapping/distance_field.hpp"
#include "ssr/mapping/occupancy_grid.hpp"
#include "ssr/planning/gap_squeeze.hpp"
#include "ssr/planning/goal_rule.hpp"
#include "ssr/planning/policy.hpp"
#include "ssr/planning/snapshot.hpp"
#include "ssr/planning/target_evidence.hpp"

namespace ssr::reasoning {
class Reasoner;
}

namespace ssr::planning {

struct StopOptions {
  GoalRuleOptions goal;
  EvidenceOptions evidence;
  double confirm_belief = 0.9;      ///< a candidate this likely is the target: approach and stop
  double reject_belief = 0.2;       ///< this unlikely: rejected
  double reconsider_margin = 1.0;   ///< log-odds a rejected candidate must gain to count again
  bool verify_sightings = true;     ///< look again at doubtful candidates (false: wait for evidence)
  double verify_distance = 8.0;     ///< a doubtful candidate this close (path m) is checked first
  int verify_views = 3;             ///< frames with it in view at the verification spot, then decide
  int verify_timeout_cycles = 60;   ///< a verification not decided by then decides on what it has
  int budget_reserve_cycles = 20;   ///< go to the best candidate this many cycles before it is needed
  double budget_min_belief = 0.3;   ///< ... or at the end of the ladder, if it is at least this likely
  double rejected_min_belief = 0.05;  ///< else the best rejected candidate this likely (1: never)
  int stuck_cycles = 20;            ///< no stuck_distance of motion with a path for this long: stuck
  double stuck_distance = 0.3;      ///< m
  int look_around_turns = 12;       ///< frontiers left, none reachable: turn this many cycles first
  bool squeeze_through_gaps = true;  ///< before giving up: the nearest frontier with the bare robot radius
  bool is_valid(std::string* error) const;
};

/// Reads the keys above (flat: the goal rule's, the evidence's and this struct's) without
/// finish(). Throws ssr::Error on a bad value.
StopOptions read_stop_options(ConfigReader& reader);

/// The one progress watchdog: the robot stayed within `distance` for `cycles` cycles although it
/// had a path, so something the map does not show (a chair leg below the obstacle band, glass)
/// blocks it. Then a small virtual obstacle is marked where the path leaves the robot, so the
/// next plan goes around it. A command to turn in place (the look-around, a viewpoint's heading,
/// a planner's spin) restarts the window (StopDecision::turned_in_place): a discrete robot turns
/// 30 deg per step without moving, and an obstacle marked then closes doorways that are open.
/// The obstacle is held (hold_obstacles) for `cycles` cycles while the robot stays within
/// `distance` of where it was marked: a 360 deg lidar sees through the unseen blocker and would
/// clear those cells within a few scans, before the robot has turned away, and the next plan would
/// lead into it again. Not longer: where it closes the only way on, a robot turning in place behind
/// it would hold it for ever.
class StuckWatchdog {
 public:
  /// A new episode: no window, no obstacle held.
  void reset() {
    recent_.clear();
    held_.clear();
  }
  /// Turning in place is not being stuck: the window starts again; held obstacles stay.
  void restart() { recent_.clear(); }
  bool update(const Vec2& robot, const std::vector<Vec2>& path, mapping::OccupancyGrid& grid,
              double robot_radius, int cycles, double distance);
  /// Marks the held obstacles occupied again (after a scan), but never under the robot's own
  /// footprint; lets go of those the robot has left by more than `distance` and of those held
  /// for `cycles` calls.
  void hold_obstacles(const Vec2& robot, mapping::OccupancyGrid& grid, double robot_radius, int cycles,
                      double distance);
  std::size_t held_count() const { return held_.size(); }

 private:
  struct Obstacle {
    Vec2 marked_at;
    std::vector<CellIndex> cells;
    int held_cycles = 0;
  };
  std::vector<Vec2> recent_;
  std::vector<Obstacle> held_;
};

class StopDecision {
 public:
  StopDecision(StopOptions options, std::shared_ptr<reasoning::Reasoner> reasoner,
               const SensorDescription& sensor, EpisodeBudget budget);
  void reset(const Goal& goal);
  void observe(const Observation& obs, const mapping::OccupancyGrid& grid);
  std::optional<Command> arrived(const Vec2& robot);
  bool stuck(const Vec2& robot, const std::vector<Vec2>& path, mapping::OccupancyGrid& grid, double robot_radius);
  std::optional<Command> take_over(const Pose2& pose, const mapping::OccupancyGrid& grid,
                                   const mapping::DistanceField& field);
  std::optional<Command> last_resort(const Pose2& pose, const mapping::OccupancyGrid& grid,
                                     const mapping::DistanceField& field, bool frontiers_left);
  /// After the last resorts and the camera sweep, with frontiers left: the nearest frontier the
  /// bare robot radius reaches (GapSqueeze), if squeeze_through_gaps.
  std::optional<Command> squeeze(const Pose2& pose, const mapping::OccupancyGrid& grid, bool frontiers_left);
  /// The end of the ladder: the best-supported candidate (approach; stop when there), else a
  /// give-up stop whose reason is `why`.
  Command final_command(const Pose2& pose, const mapping::OccupancyGrid& grid,
                        const mapping::DistanceField& field, const std::string& why);
  /// The planner told the robot to turn in place: not being stuck (StuckWatchdog).
  void turned_in_place() { watchdog_.restart(); }
  /// Virtual obstacles the watchdog holds against the scans (StuckWatchdog::hold_obstacles).
  std::size_t held_obstacles() const { return watchdog_.held_count(); }
  /// The planner has somewhere to go again: the next dead end may look around again.
  void keep_looking() { look_around_left_ = options_.look_around_turns; }

  const StopOptions& options() const { return options_; }
  const TargetEvidence& evidence() const { return evidence_; }
  /// What the last command was for: "approach", "verify", "inspect", "budget", "last_candidate",
  /// "look", "squeeze", "done"; "" when the planner explores. "look" and "squeeze" are the
  /// ladder's: a planner follows them without treating them as its own goal (which would re-arm
  /// the look-around).
  const std::string& mode() const { return mode_; }
  /// The candidate the last command went for, if any (snapshots).
  std::optional<Vec2> target() const;
  const std::map<std::string, std::int64_t>& counters() const { return counters_; }
  /// Is the candidate trusted (belief >= confirm_belief, not rejected)?
  bool trusted(const TargetCandidate& c) const;

 private:
  struct Verification {
    std::size_t candidate = 0;
    CellIndex view;
    bool inspecting = false;
    int views = 0;
    int started = 0;
  };
  void update_states();
  void reject(std::size_t i, const char* counter);
  std::optional<std::size_t> nearest_trusted(const Vec2& robot) const;
  std::optional<std::size_t> best_supported() const;
  bool doubtful(const TargetCandidate& c) const;
  bool budget_low(const Vec2& robot, const mapping::DistanceField& field, const mapping::OccupancyGrid& grid,
                  const Vec2& target) const;
  std::optional<Command> go_to(std::size_t i, const Vec2& robot, const mapping::OccupancyGrid& grid,
                               const mapping::DistanceField& field, const std::string& mode, const std::string& why);
  std::optional<Command> verify(const Pose2& pose, const mapping::OccupancyGrid& grid,
                                const mapping::DistanceField& field, double max_distance, bool last_resort);
  std::optional<CellIndex> view_cell(const TargetCandidate& c, const mapping::OccupancyGrid& grid,
                                     const mapping::DistanceField& field) const;
  std::string describe(const TargetCandidate& c) const;
  Command command(std::vector<Vec2> path, std::string reason, std::string mode);

  StopOptions options_;
  EpisodeBudget budget_;
  TargetEvidence evidence_;
  StuckWatchdog watchdog_;
  GapSqueeze squeeze_;
  Goal goal_;
  int cycle_ = 0;
  double time_ = 0, first_time_ = 0;
  double travelled_ = 0;
  std::optional<Vec2> last_position_;
  std::optional<Verification> verification_;
  std::optional<std::size_t> heading_for_;  ///< candidate of the last approach / budget command
  std::optional<std::size_t> final_;        ///< the budget's or the ladder's last candidate
  int no_path_cycles_ = 0;
  int look_around_left_ = 0;
  std::string mode_;
  std::map<std::string, std::int64_t> counters_;
};

/// Snapshot layer "goal_sightings": every candidate, valued by its belief.
void add_stop_layers(const StopDecision& stop, PlannerSnapshot& snapshot);

}  // namespace ssr::planning
