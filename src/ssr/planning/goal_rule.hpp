// SPDX-License-Identifier: Apache-2.0
#pragma once
// The one goal-confirmation and stop rule of every planner (docs/evaluation.md §Goal rule), with
// one set of keys read by read_goal_rule_options() from each planner's flat config, so
// `--set planner.confirmations=3` reaches them all.
//
// Vocabulary: the target and every detection label are compared as canonical knowledge-base
// categories (Reasoner::canonical_category: "fridge" and "refrigerator" are one category). A label
// the reasoner does not know is compared as written.
// Confirmation: detections of the target with confidence >= confidence_threshold are clustered
// (within merge_radius of a cluster's confidence-weighted mean position); a cluster seen in at
// least `confirmations` different cycles is a confirmed target. Stop: within
// reach() = success_distance - stop_margin of the confirmed target nearest the robot. Approach:
// drive to the nearest reachable cell a little inside reach(). A target the map gives no path to
// (or the robot makes no progress toward) for give_up_cycles cycles is abandoned.
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "ssr/core/config.hpp"
#include "ssr/core/types.hpp"
#include "ssr/mapping/distance_field.hpp"
#include "ssr/mapping/occupancy_grid.hpp"
#include "ssr/planning/snapshot.hpp"

namespace ssr::reasoning {
class Reasoner;
}

namespace ssr::planning {

struct GoalRuleOptions {
  double success_distance = 1.0;      ///< the benchmark's success distance (m)
  double stop_margin = 0.25;          ///< stop this much inside it (m)
  double confidence_threshold = 0.5;  ///< weaker target detections are ignored
  int confirmations = 2;              ///< cycles with a sighting before the target is trusted
  double merge_radius = 1.0;          ///< sightings this close are the same object (m)
  int give_up_cycles = 40;            ///< cycles without a path before a target is abandoned
  /// Close look: every target is trusted only after `confirmations` cycles with a sighting from
  /// within close_look_distance as well (the detector errs least close by; docs/evaluation.md).
  bool close_look = false;
  double close_look_distance = 2.0;  ///< a sighting from at most this far is a close one (m)
  double reach() const { return success_distance - stop_margin; }
  bool is_valid(std::string* error) const;
};

/// Reads the keys above (flat) from `reader`, without finish(). Throws ssr::Error on a bad value.
GoalRuleOptions read_goal_rule_options(ConfigReader& reader);

/// Does a detection label name the target? Compared as canonical categories, cached per label.
class CategoryMatcher {
 public:
  /// `reasoner` null: labels are compared as written.
  explicit CategoryMatcher(std::shared_ptr<reasoning::Reasoner> reasoner = nullptr)
      : reasoner_(std::move(reasoner)) {}
  void reset(const std::string& target);
  bool matches(const std::string& label);
  /// The canonical category of `label`, or `label` itself when the reasoner does not know it.
  std::string canonical(const std::string& label) const;

 private:
  std::shared_ptr<reasoning::Reasoner> reasoner_;
  std::string target_;
  std::unordered_map<std::string, bool> cache_;
};

/// Clusters target sightings; reports confirmed targets and unconfirmed candidates.
class GoalTracker {
 public:
  struct Cluster {
    Vec2 position;
    double weight = 0;
    int cycles = 0;
    int last_cycle = -1;
    bool abandoned = false;
    /// Close-look rule (the `close_look` key, or `ssr`'s context_check, docs/planner.md §11.2): a
    /// cluster marked so is trusted only after `confirmations` cycles with a sighting from within
    /// close_look_distance.
    bool needs_close_look = false;
    int close_cycles = 0;
    int close_last_cycle = -1;
  };

  explicit GoalTracker(GoalRuleOptions options = {},
                       std::shared_ptr<reasoning::Reasoner> reasoner = nullptr)
      : options_(options), matcher_(std::move(reasoner)) {}
  void reset(const std::string& category);
  /// Feeds one cycle's detections; returns how many were confident sightings of the target.
  /// With `robot`, a sighting from within close_look_distance also counts as a close one.
  int observe(const std::vector<Detection>& detections, int cycle, std::optional<Vec2> robot = std::nullopt);
  /// Seen in `confirmations` cycles, and in as many close ones when it needs a close look.
  bool trusted(const Cluster& c) const;
  /// Index of the confirmed, not abandoned cluster nearest `robot`, if any.
  std::optional<std::size_t> confirmed(const Vec2& robot) const;
  /// The unconfirmed, not abandoned cluster with the most cycles (ties: highest weight), if any:
  /// a single sighting worth a second look (verification).
  std::optional<std::size_t> candidate() const;
  Cluster& cluster(std::size_t i) { return clusters_.at(i); }
  const std::vector<Cluster>& clusters() const { return clusters_; }
  const GoalRuleOptions& options() const { return options_; }
  CategoryMatcher& matcher() { return matcher_; }

 private:
  GoalRuleOptions options_;
  CategoryMatcher matcher_;
  std::vector<Cluster> clusters_;
};

/// The nearest cell the robot's field reached a little (one cell) inside reach() of `target`, so
/// the waypoint tolerance cannot leave the robot outside.
std::optional<CellIndex> approach_cell(const mapping::OccupancyGrid& grid,
                                       const mapping::DistanceField& field, const Vec2& target,
                                       const GoalRuleOptions& options);

/// The approach decision for one cycle.
struct Approach {
  bool stop = false;
  std::vector<Vec2> path;  ///< empty with stop == false: no path this cycle
};

/// Stop if within reach() of `target`, else a path (from `field`, computed from the robot) to
/// approach_cell().
Approach approach_target(const mapping::OccupancyGrid& grid, const mapping::DistanceField& field,
                         const Vec2& robot, const Vec2& target, const GoalRuleOptions& options);

/// The confirmed-goal branch, once per cycle. With a confirmed target (nearest to the robot):
/// `command` stops when within reach, else follows a path toward it. A target without a path, or
/// with the robot stuck, for give_up_cycles consecutive cycles is abandoned (`abandoned` set;
/// exploration resumes). No command: the caller explores.
struct GoalDecision {
  std::optional<Command> command;
  bool abandoned = false;
};
GoalDecision approach_confirmed_goal(GoalTracker& tracker, const mapping::OccupancyGrid& grid,
                                     const mapping::DistanceField& field, const Vec2& robot,
                                     bool stuck, int& no_path_cycles);

/// The planner's map as a snapshot layer.
MapSnapshot map_snapshot(const mapping::OccupancyGrid& grid);

}  // namespace ssr::planning
