// SPDX-License-Identifier: Apache-2.0
#pragma once
// The SSR-ZSON planner (paper §III) as a planning::Policy, registered as `ssr`; with semantics off
// it is the ablation `ssr_geometric`; with TARE's global layer (tare_subspaces.hpp) instead of the
// paper's regions, no semantics and no coverage memory it is the `tare` baseline. One control cycle:
//   every step:  occupancy + camera coverage from the lidar/pose, detections -> buffer -> relevance
//                of new labels -> semantic cloud, coverage memory (§III-D); the stop decision
//                (stop_decision.hpp, shared by every planner) takes the detections as evidence
//                and stops at a believed target within reach; its stuck watchdog.
//   each replan (at most every replan_period_s of observation time, or when the path ran out):
//                the stop decision first (approach, budget, verification); else viewpoints in the local horizon (§III-C) ->
//                two-stage screening -> regions scored, to-explore list, target region (or, in
//                `tare`, subspace statuses and the global tour's first exploring subspace) ->
//                TSP tour from the robot through the final viewpoints, ending at the target
//                region's anchor when that region is elsewhere -> path to the first tour stop;
//                no viewpoint: path to the target region; nothing: nearest reachable frontier;
//                nothing at all: the stop decision's last resorts, a camera sweep of the
//                surfaces the camera has not seen (once), then its final command.
#include <chrono>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "ssr/core/random.hpp"
#include "ssr/mapping/coverage_memory.hpp"
#include "ssr/mapping/distance_field.hpp"
#include "ssr/mapping/occupancy_grid.hpp"
#include "ssr/mapping/subregion_grid.hpp"
#include "ssr/planning/stop_decision.hpp"
#include "ssr/planning/policy.hpp"
#include "ssr/planning/ssr/camera_coverage.hpp"
#include "ssr/planning/ssr/region_planner.hpp"
#include "ssr/planning/ssr/room_beliefs.hpp"
#include "ssr/planning/ssr/semantic_layer.hpp"
#include "ssr/planning/ssr/ssr_options.hpp"
#include "ssr/planning/ssr/tare_subspaces.hpp"
#include "ssr/planning/ssr/tsp.hpp"
#include "ssr/planning/ssr/viewpoints.hpp"

namespace ssr::planning::ssr_planner {

/// What the current exploration goal is, so the next replan can decide whether to keep it.
enum class GoalKind { kOther, kViewpoint, kRegion, kFrontier };

/// The global layer's answer of one replan.
struct GlobalChoice {
  std::optional<mapping::RegionIndex> target;  ///< sub-region (or TARE subspace) to head for
  std::optional<Vec2> anchor;                  ///< where to go to enter it
  bool elsewhere = false;                      ///< the target is not where the robot is
  std::string name;                            ///< for the command's reason
};

class SsrPolicy final : public Policy {
 public:
  /// Throws ssr::Error on invalid options, or when semantics are on and `reasoner` is null.
  SsrPolicy(SsrOptions options, std::shared_ptr<reasoning::Reasoner> reasoner, std::uint64_t seed,
            const SensorDescription& sensor = {}, EpisodeBudget budget = {});

  void reset(const Goal& goal) override;
  Command step(const Observation& obs) override;
  PlannerStats stats() const override;
  PlannerSnapshot snapshot() const override;

  const SsrOptions& options() const { return options_; }
  const mapping::OccupancyGrid& grid() const { return *grid_; }
  const mapping::SubregionGrid& subregions() const { return subregions_; }
  const ViewpointSet& viewpoints() const { return viewpoints_; }
  const RegionPlanner& regions() const { return region_planner_; }
  const TareSubspaces& subspaces() const { return subspaces_; }
  const std::string& mode() const { return mode_; }
  /// Room beliefs of this episode (room_lookahead); null when off or the target has no room facts.
  const RoomBeliefs* room_beliefs() const { return room_beliefs_.get(); }
  /// From the next reset() on, room beliefs come from `truth` instead of the objects seen
  /// (RoomBeliefs::use_truth, with `next_door` as there). Ground truth: for eval's room bounds only.
  void set_room_truth(RoomTruth truth, bool next_door = false) {
    room_truth_ = std::move(truth);
    room_truth_next_door_ = next_door;
  }

 private:
  Command plan(const Observation& obs);
  /// plan()'s last resorts, in order (ssr_give_up.cpp).
  Command give_up_ladder(const Observation& obs, const Vec2& robot);
  /// A command of the stop decision, followed like an exploration path (ssr_give_up.cpp).
  Command take(Command command);
  bool blocked(const Vec2& p) const;
  void prune_path(const Vec2& robot);
  void track_progress(const Vec2& robot);
  /// `heading`: the yaw to face at the goal (Command::heading), for a viewpoint scored for one.
  Command follow(std::vector<Vec2> path, const Vec2& goal, std::string reason, std::string mode,
                 GoalKind kind = GoalKind::kOther, std::optional<double> heading = std::nullopt);
  std::optional<Command> look_around_first(const Pose2& pose);
  std::optional<Command> face_viewpoint_heading(const Pose2& pose);
  /// The heading a viewpoint was scored for; none when the sensor sees all around.
  std::optional<double> view_heading(const Viewpoint& v) const;
  /// view_heading() of this cycle's final viewpoint at `p` (none if it is not one).
  std::optional<double> final_viewpoint_heading(const Vec2& p) const;
  std::optional<Command> keep_commitment(const std::optional<mapping::RegionIndex>& target, bool local_work);
  /// The global layers: the paper's regions (region_planner.hpp) or TARE's subspaces.
  GlobalChoice choose_region(const Vec2& robot, const Box2& horizon);
  GlobalChoice choose_subspace(const Vec2& robot);
  std::string global_name(const mapping::RegionIndex& target) const;
  /// focus_target_region, which applies to sub-regions only.
  bool focuses_on_target() const;
  void add_ms(const char* stage, std::chrono::steady_clock::time_point since);
  const ViewpointEvaluator& evaluator() const { return sweeping_ ? sweep_evaluator_ : evaluator_; }
  /// What S_sem-density counts: the cloud's object instances (density_over_instances) or its points.
  const SemanticIndex& density_cloud() const {
    return options_.density_over_instances ? semantic_.instances() : semantic_.index();
  }

  SsrOptions options_;
  std::uint64_t seed_;
  Rng rng_;
  std::unique_ptr<mapping::OccupancyGrid> grid_;
  CameraCoverage camera_;
  mapping::SubregionGrid subregions_;
  mapping::CoverageMemory coverage_;
  SemanticLayer semantic_;
  StopDecision stop_;                   ///< the stop decision of every planner
  std::shared_ptr<const reasoning::KnowledgeBase> knowledge_;  ///< room facts (room_lookahead)
  std::unique_ptr<RoomModel> room_model_;
  std::unique_ptr<RoomBeliefs> room_beliefs_;
  RoomTruth room_truth_;  ///< set_room_truth(); empty for every planner
  bool room_truth_next_door_ = false;
  int cycle_ = 0;
  Vec2 robot_;                          ///< position of the last observation
  ViewpointEvaluator evaluator_;
  ViewpointEvaluator sweep_evaluator_;  ///< counts unseen surfaces too (camera sweep)
  bool sweeping_ = false;               ///< lidar exploration done, target not found: camera sweep
  RegionPlanner region_planner_;
  TareSubspaces subspaces_;             ///< global_layer "subspaces": cells of local_horizon_size / 5
  std::unique_ptr<TspSolver> tsp_;
  mapping::DistanceField field_;
  mapping::DistanceField scratch_field_;

  Goal goal_;
  ViewpointSet viewpoints_;
  std::vector<Vec2> tour_;
  std::vector<Vec2> path_;
  std::optional<Vec2> path_goal_;
  std::optional<double> path_heading_;  ///< heading to face at path_goal_ (a narrow camera's viewpoint)
  std::optional<double> facing_;        ///< arrived: turning to this heading before the next plan
  int facing_cycles_left_ = 0;
  int look_around_left_ = 0;            ///< turns in place still to make (start_look_around, goal_look_around)
  int look_around_turns_ = 0;           ///< of how many
  const char* look_around_why_ = "";
  GoalKind goal_kind_ = GoalKind::kOther;
  std::optional<mapping::RegionIndex> goal_region_;  ///< target region of a kRegion goal
  std::optional<double> last_plan_time_;
  std::vector<Vec2> visited_goals_;   ///< goals reached or given up: not chosen again
  double best_goal_distance_ = 0;     ///< closest the robot got to path_goal_
  int cycles_without_progress_ = 0;
  std::string reason_;
  std::string mode_ = "explore";
  PlannerStats stats_;
};

/// Factories for the registry: `ssr`, `ssr_paper` (§III as written, SsrOptions::paper()),
/// `ssr_geometric` (= ssr with semantics off) and `tare` (SsrOptions::tare()). A null config gives
/// the defaults; a null reasoner makes the default `kb` one.
std::unique_ptr<Policy> make_ssr_policy(const PolicyContext& context);
std::unique_ptr<Policy> make_ssr_paper_policy(const PolicyContext& context);
std::unique_ptr<Policy> make_ssr_geometric_policy(const PolicyContext& context);
std::unique_ptr<Policy> make_tare_policy(const PolicyContext& context);

}  // namespace ssr::planning::ssr_planner
