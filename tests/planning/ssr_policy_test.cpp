// SPDX-License-Identifier: Apache-2.0
// Planner-level tests without the simulator: a hand-made 2D world of wall segments, a planar lidar
// ring cast against it, a camera-cone "detector" and a robot that follows Command.path.
#include "ssr/planning/ssr/ssr_policy.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <optional>
#include <string>

#include "ssr/core/config.hpp"
#include "ssr/planning/policy.hpp"

namespace ssr::planning::ssr_planner {
namespace {

struct Segment {
  Vec2 a, b;
};

struct MiniWorld {
  std::vector<Segment> walls;
  std::optional<Vec3> target;  ///< a "toilet" the camera can detect
  double lidar_range = 15.0;
  double camera_range = 4.5;  // at least the planner's sensor_range (4 m)
  double camera_fov = 87.0 * M_PI / 180.0;
  bool sink_beside_target = true;  ///< the target's context: a related object next to it
  std::string label_up_close;      ///< a look-alike: within 2.5 m the detector names it this

  // Distance along the ray from p in direction d to the nearest wall (or infinity).
  double cast(const Vec2& p, const Vec2& d) const {
    double best = std::numeric_limits<double>::infinity();
    for (const auto& w : walls) {
      const Vec2 e = w.b - w.a;
      const double den = d.cross(e);
      if (std::fabs(den) < 1e-12) continue;
      const Vec2 ap = w.a - p;
      const double t = ap.cross(e) / den;
      const double u = ap.cross(d) / den;
      if (t > 0 && u >= 0 && u <= 1) best = std::min(best, t);
    }
    return best;
  }

  Observation observe(double time, const Pose2& pose) const {
    Observation o;
    o.time = time;
    o.pose = pose;
    o.lidar_origin = {pose.x, pose.y, 0.5};
    constexpr int kRays = 720;
    for (int k = 0; k < kRays; ++k) {
      const double a = 2 * M_PI * k / kRays;
      const Vec2 d{std::cos(a), std::sin(a)};
      const double t = std::min(cast(pose.position(), d), 30.0);
      const Vec2 hit = pose.position() + d * t;
      o.lidar_world.push_back({hit.x, hit.y, 0.5});
    }
    if (target) {
      const Vec2 v = target->xy() - pose.position();
      const double ang = std::fabs(wrap_angle(std::atan2(v.y, v.x) - pose.yaw));
      if (v.norm() <= camera_range && ang <= camera_fov / 2 && cast(pose.position(), v / v.norm()) > v.norm()) {
        const bool close = v.norm() <= 2.5 && !label_up_close.empty();
        o.detections.push_back({close ? label_up_close : "toilet", 0.9, *target, 400});
        if (sink_beside_target) o.detections.push_back({"sink", 0.8, *target + Vec3{0.5, 0, 0}, 200});
      }
    }
    return o;
  }
};

// Square room [-3, 3]² with a 1.2 m door in the east wall at y in [-0.6, 0.6], and a corridor beyond it.
MiniWorld room_with_exit() {
  MiniWorld w;
  w.walls = {{{-3, -3}, {3, -3}}, {{-3, 3}, {3, 3}}, {{-3, -3}, {-3, 3}},
             {{3, -3}, {3, -0.6}}, {{3, 0.6}, {3, 3}},
             {{3, -0.6}, {12, -0.6}}, {{3, 0.6}, {12, 0.6}}, {{12, -0.6}, {12, 0.6}}};
  return w;
}

// Moves the robot up to 0.25 m along the commanded path and turns it toward the motion.
Pose2 drive(const Pose2& pose, const std::vector<Vec2>& path) {
  constexpr double kStep = 0.25;
  Pose2 p = pose;
  double budget = kStep;
  for (const auto& w : path) {
    const Vec2 d = w - p.position();
    const double n = d.norm();
    if (n < 1e-6) continue;
    const double m = std::min(n, budget);
    p.x += d.x / n * m;
    p.y += d.y / n * m;
    p.yaw = std::atan2(d.y, d.x);
    budget -= m;
    if (budget <= 1e-9) break;
  }
  return p;
}

// A planner context whose config holds one `key=value` override.
PolicyContext context_with(const std::string& assignment) {
  YAML::Node config;
  apply_override(config, assignment);
  PolicyContext ctx;
  ctx.config = config;
  return ctx;
}

struct RunResult {
  Pose2 final_pose;
  bool stopped = false;
  std::string reason;
  int steps = 0;
  double max_x = -1e9;
};

RunResult simulate(Policy& policy, const MiniWorld& world, Pose2 start, int max_steps) {
  RunResult r;
  Pose2 pose = start;
  for (int k = 0; k < max_steps; ++k) {
    const Command c = policy.step(world.observe(0.5 * k, pose));
    r.steps = k + 1;
    r.reason = c.reason;
    if (c.stop) {
      r.stopped = true;
      break;
    }
    pose = drive(pose, c.path);
    r.max_x = std::max(r.max_x, pose.x);
  }
  r.final_pose = pose;
  return r;
}

TEST(SsrPolicy, HeadsForTheOnlyExit) {
  const MiniWorld world = room_with_exit();
  for (const char* name : {"ssr", "ssr_geometric", "tare"}) {
    auto policy = make_policy(name, PolicyContext{});
    policy->reset({"toilet", "find a toilet"});
    const RunResult r = simulate(*policy, world, {-1.5, 0.5, 0.0}, 200);
    EXPECT_GT(r.max_x, 4.0) << name << " never went through the door; last reason: " << r.reason;
  }
}

TEST(SsrPolicy, ApproachesAConfirmedTargetAndStopsNearIt) {
  MiniWorld world = room_with_exit();
  world.target = Vec3{-2.0, -2.2, 0.4};
  // The lidar maps this empty room whole from the start, so only camera coverage makes the robot
  // look around it (with camera_coverage=off it leaves through the door: nothing unknown inside).
  YAML::Node config;
  apply_override(config, "camera_coverage=surfaces");
  PolicyContext ctx;
  ctx.config = config;
  auto policy = make_policy("ssr", ctx);
  policy->reset({"toilet", "I need a toilet"});
  const RunResult r = simulate(*policy, world, {1.5, 1.5, M_PI}, 300);
  ASSERT_TRUE(r.stopped) << r.reason;
  EXPECT_NE(r.reason.find("goal reached"), std::string::npos) << r.reason;
  EXPECT_LE(distance(r.final_pose.position(), world.target->xy()), 1.0);
}

TEST(SsrPolicy, CameraSweepFindsATargetTheLidarExplorationMissed) {
  // Defaults (camera_coverage=off, camera_sweep=true): the lidar maps the room whole at once and the
  // robot leaves to explore the corridor; with nothing unknown left it sweeps the unseen surfaces,
  // sees the target and stops next to it.
  MiniWorld world = room_with_exit();
  world.target = Vec3{-2.0, -2.2, 0.4};
  auto policy = make_policy("ssr", PolicyContext{});
  policy->reset({"toilet", "I need a toilet"});
  const RunResult r = simulate(*policy, world, {1.5, 1.5, 0.0}, 400);
  ASSERT_TRUE(r.stopped) << r.reason;
  EXPECT_NE(r.reason.find("goal reached"), std::string::npos) << r.reason;
  EXPECT_LE(distance(r.final_pose.position(), world.target->xy()), 1.0);
  EXPECT_EQ(policy->stats().counters.at("camera_sweeps"), 1);
  // Without the sweep the same run ends with "exploration complete" and no target.
  YAML::Node config;
  apply_override(config, "camera_sweep=false");
  PolicyContext ctx;
  ctx.config = config;
  auto no_sweep = make_policy("ssr", ctx);
  no_sweep->reset({"toilet", "I need a toilet"});
  const RunResult n = simulate(*no_sweep, world, {1.5, 1.5, 0.0}, 400);
  EXPECT_EQ(n.reason, "exploration complete: no frontier or active region left");
}

TEST(SsrPolicy, TareToursSubspacesWithoutCoverageMemoryOrRegionScores) {
  const MiniWorld world = room_with_exit();
  auto policy = make_policy("tare", PolicyContext{});
  policy->reset({"toilet", "find a toilet"});
  const RunResult r = simulate(*policy, world, {-1.5, 0.5, 0.0}, 200);
  EXPECT_GT(r.max_x, 4.0) << r.reason;
  auto counters = policy->stats().counters;
  EXPECT_GT(counters["subspaces_exploring"] + counters["subspaces_covered"], 0);
  EXPECT_EQ(counters["regions_worthless"], 0);  // no coverage memory
  EXPECT_EQ(counters["global_evaluations"], 0);  // no region scoring
  // The same walk as ssr_geometric marks regions worthless and scores regions.
  auto twin = make_policy("ssr_geometric", PolicyContext{});
  twin->reset({"toilet", "find a toilet"});
  simulate(*twin, world, {-1.5, 0.5, 0.0}, 200);
  EXPECT_GT(twin->stats().counters["global_evaluations"], 0);
}

// The coverage memory's keys decide which regions a walk leaves worthless (the tour then skips
// their viewpoints). ssr_geometric takes the walk of TareToursSubspaces... (defaults: 7 worthless;
// ssr the same, nothing here is related to a toilet). ssr_paper ends that walk within 60 steps with
// "exploration complete" and 0 to 2 worthless, depending on the last bit of libm's sin and cos
// (x86-64 and arm64 differ), so it walks a corridor twice as long from the room's far corner
// (defaults: 4 on x86-64, 3 on arm64), where each assignment leaves fewer. The references of
// tests/eval/every_key_test.cpp leave one or two and want nothing more from them.
TEST(SsrPolicy, TheCoverageMemoryKeysDecideWhichRegionsBecomeWorthless) {
  MiniWorld long_corridor = room_with_exit();
  long_corridor.walls.pop_back();  // the corridor's end wall, moved from x = 12 to x = 24
  long_corridor.walls[5].b.x = long_corridor.walls[6].b.x = 24;
  long_corridor.walls.push_back({{24, -0.6}, {24, 0.6}});
  struct Walk {
    MiniWorld world;
    Pose2 start;
    int steps;
  };
  const std::map<std::string, Walk> walks{{"ssr_geometric", {room_with_exit(), {-1.5, 0.5, 0.0}, 200}},
                                          {"ssr_paper", {long_corridor, {-2.0, -2.0, 0.0}, 300}}};
  auto worthless = [&](const std::string& planner, const char* assignment) {
    YAML::Node config;
    if (assignment) apply_override(config, assignment);
    auto policy = make_policy(planner, PolicyContext{config, nullptr, 0});
    policy->reset({"toilet", "find a toilet"});
    const Walk& walk = walks.at(planner);
    simulate(*policy, walk.world, walk.start, walk.steps);
    const auto counters = policy->stats().counters;
    const auto it = counters.find("regions_worthless");
    return it == counters.end() ? 0 : it->second;
  };
  std::map<std::string, std::int64_t> defaults;
  for (const auto& [planner, walk] : walks) {
    defaults[planner] = worthless(planner, nullptr);
    EXPECT_GT(defaults[planner], 0) << planner;
  }
  for (const char* assignment :
       {"use_coverage_memory=false", "coverage_cells=2", "coverage_tau=0.8", "fov_radius=1.5"}) {
    EXPECT_NE(worthless("ssr_geometric", assignment), defaults["ssr_geometric"]) << assignment;
  }
  for (const char* assignment : {"coverage_tau=0.8", "fov_radius=1.5", "heading_min_displacement=0.5"}) {
    EXPECT_LT(worthless("ssr_paper", assignment), defaults["ssr_paper"]) << assignment;
  }
}

TEST(SsrPolicy, PlannersRefuseTheKeysTheyIgnore) {
  const auto with = context_with;
  // Semantics: ssr reads them, neither geometric planner does.
  EXPECT_NO_THROW(make_policy("ssr", with("lambda2=0.3")));
  EXPECT_THROW(make_policy("ssr_geometric", with("lambda2=0.3")), Error);
  EXPECT_THROW(make_policy("tare", with("room_lookahead=true")), Error);
  // Coverage memory and region scoring: ssr_geometric has them, tare has TARE's subspaces instead.
  EXPECT_NO_THROW(make_policy("ssr_geometric", with("coverage_tau=0.6")));
  EXPECT_THROW(make_policy("tare", with("coverage_tau=0.6")), Error);
  EXPECT_THROW(make_policy("tare", with("region_distance_scale=4")), Error);
  // What every planner of the pipeline shares stays.
  EXPECT_NO_THROW(make_policy("tare", with("local_horizon_size=12")));
  EXPECT_NO_THROW(make_policy("tare", with("occupancy.robot_radius=0.2")));
  // TARE's global layer is a key of ssr too (an ablation), with its value checked.
  EXPECT_NO_THROW(make_policy("ssr", with("global_layer=subspaces")));
  EXPECT_THROW(make_policy("ssr", with("global_layer=subspace")), Error);
}

TEST(SsrPolicy, StopsWhenAClosedRoomIsExplored) {
  MiniWorld world;
  world.walls = {{{-2, -2}, {2, -2}}, {{-2, 2}, {2, 2}}, {{-2, -2}, {-2, 2}}, {{2, -2}, {2, 2}}};
  auto policy = make_policy("tare", PolicyContext{});
  policy->reset({"toilet", "find a toilet"});
  const RunResult r = simulate(*policy, world, {0.0, 0.0, 0.0}, 400);
  ASSERT_TRUE(r.stopped) << r.reason;
  EXPECT_EQ(r.reason, "exploration complete: no frontier or active region left");
}

TEST(SsrPolicy, ReplansAtMostEveryReplanPeriod) {
  const MiniWorld world = room_with_exit();
  YAML::Node config;
  apply_override(config, "replan_period_s=2.0");
  PolicyContext ctx;
  ctx.config = config;
  auto policy = make_policy("tare", ctx);
  policy->reset({"toilet", "find a toilet"});
  const RunResult r = simulate(*policy, world, {-1.5, 0.5, 0.0}, 40);  // 20 s of observation time
  ASSERT_FALSE(r.stopped) << r.reason;
  const auto s = policy->stats();
  EXPECT_EQ(s.counters.at("cycles"), 40);
  // At most one replan per 2 s (plus replans when a path ran out early).
  EXPECT_LE(s.counters.at("replans"), 40 / 4 + 8);
  EXPECT_GE(s.counters.at("replans"), 10);
  for (const char* stage : {"mapping", "reasoning", "viewpoints", "regions"}) {
    EXPECT_TRUE(s.stage_ms.count(stage)) << stage;
  }
}

TEST(SsrPolicy, StartLookAroundTurnsInPlaceBeforeTheFirstPlanOfEachEpisode) {
  const MiniWorld world = room_with_exit();
  auto policy = make_policy("ssr", context_with("start_look_around=3"));
  for (int episode = 0; episode < 2; ++episode) {
    policy->reset({"toilet", "find a toilet"});
    Pose2 pose{-1.5, 0.5, 0.4};
    for (int k = 1; k <= 3; ++k) {
      const Command c = policy->step(world.observe(0.5 * k, pose));
      ASSERT_FALSE(c.stop);
      EXPECT_TRUE(c.path.empty()) << "turn " << k;
      ASSERT_TRUE(c.heading.has_value());
      EXPECT_NEAR(*c.heading, wrap_angle(pose.yaw - M_PI / 6), 1e-12);  // TURN_RIGHT, 30 deg
      EXPECT_EQ(c.reason, "look around before the first plan (" + std::to_string(k) + "/3)");
      pose.yaw = *c.heading;
    }
    const Command first_plan = policy->step(world.observe(2.0, pose));
    EXPECT_FALSE(first_plan.path.empty()) << first_plan.reason;
    EXPECT_EQ(policy->stats().counters.at("look_around_first_turns"), 3);
  }
  for (const char* bad : {"start_look_around=-1", "start_look_around=25"}) {
    EXPECT_THROW(make_policy("ssr", context_with(bad)), Error) << bad;
  }
}

TEST(SsrPolicy, SnapshotHasTheFigureFiveLayers) {
  MiniWorld world = room_with_exit();
  world.target = Vec3{-2.0, -2.2, 0.4};
  auto policy = make_policy("ssr", PolicyContext{});
  policy->reset({"toilet", "I need a toilet"});
  simulate(*policy, world, {-1.0, -1.0, 1.0}, 3);  // facing away from the target: exploring
  const PlannerSnapshot s = policy->snapshot();
  for (const char* layer : {"viewpoints_sampled", "viewpoints_weighted", "viewpoints_final", "semantic_points"}) {
    EXPECT_TRUE(s.points.count(layer)) << layer;
  }
  EXPECT_FALSE(s.points.at("viewpoints_sampled").empty());
  EXPECT_GT(s.map.width, 0);
  EXPECT_FALSE(s.regions.empty());
}

TEST(SsrPolicy, SemanticsOffIsExactlySsrGeometric) {
  // A world with a related object in view (the mini world's sink next to the toilet target).
  MiniWorld world = room_with_exit();
  world.target = Vec3{10.0, 0.0, 0.4};
  YAML::Node config;
  apply_override(config, "use_semantics=false");
  apply_override(config, "lambda2=0");
  PolicyContext off;
  off.config = config;
  off.seed = 5;
  PolicyContext plain;
  plain.seed = 5;
  auto a = make_policy("ssr", off);
  auto b = make_policy("ssr_geometric", plain);
  a->reset({"toilet", "x"});
  b->reset({"toilet", "x"});
  Pose2 pa{-1.5, 0.5, 0.0}, pb = pa;
  for (int k = 0; k < 60; ++k) {
    const Command ca = a->step(world.observe(0.5 * k, pa));
    const Command cb = b->step(world.observe(0.5 * k, pb));
    ASSERT_EQ(ca.path, cb.path) << "cycle " << k;
    ASSERT_EQ(ca.reason, cb.reason) << "cycle " << k;
    if (ca.stop) break;
    pa = drive(pa, ca.path);
    pb = drive(pb, cb.path);
  }
}

TEST(SsrPolicy, SameSeedSameCommands) {
  const MiniWorld world = room_with_exit();
  PolicyContext ctx;
  ctx.seed = 17;
  auto a = make_policy("ssr", ctx);
  auto b = make_policy("ssr", ctx);
  a->reset({"toilet", "x"});
  b->reset({"toilet", "x"});
  const RunResult ra = simulate(*a, world, {-1.5, 0.5, 0.0}, 30);
  const RunResult rb = simulate(*b, world, {-1.5, 0.5, 0.0}, 30);
  EXPECT_EQ(ra.final_pose, rb.final_pose);
  EXPECT_EQ(ra.reason, rb.reason);
}

TEST(SsrPolicy, PaperSwitchesSetOffAreTheDefaults) {
  // The four switches of docs/planner.md §2.4, §2.5, §3.1, §3.2 written out as false (with their
  // parameters changed, which must then not matter): the same commands as the defaults.
  const MiniWorld world = room_with_exit();
  YAML::Node config;
  for (const char* kv : {"dynamic_lambdas=false", "density_over_instances=false", "semantic_activation=false",
                         "region_score_as_written=false", "lambda_semantic_saturation=5", "instance_radius=0.3",
                         "semantic_activation_threshold=0.1", "activation_persistence_cycles=1",
                         // ... and the three further ideas of §11
                         "semantic_gain=false", "region_evidence=false"}) {
    apply_override(config, kv);
  }
  PolicyContext off;
  off.config = config;
  off.seed = 9;
  PolicyContext plain;
  plain.seed = 9;
  auto a = make_policy("ssr", off);
  auto b = make_policy("ssr", plain);
  a->reset({"toilet", "x"});
  b->reset({"toilet", "x"});
  Pose2 pose{-1.5, 0.5, 0.0};
  for (int k = 0; k < 60; ++k) {
    const Command ca = a->step(world.observe(0.5 * k, pose));
    const Command cb = b->step(world.observe(0.5 * k, pose));
    ASSERT_EQ(ca.path, cb.path) << "cycle " << k;
    ASSERT_EQ(ca.reason, cb.reason) << "cycle " << k;
    if (ca.stop) break;
    pose = drive(pose, ca.path);
  }
}

TEST(SsrPolicy, EachPaperSwitchStillLeavesByTheOnlyExitAndIsDeterministic) {
  const MiniWorld world = room_with_exit();
  for (const char* kv : {"dynamic_lambdas=true", "density_over_instances=true", "semantic_activation=true",
                         "region_score_as_written=true", "semantic_gain=true", "region_evidence=true"}) {
    YAML::Node config;
    apply_override(config, kv);
    PolicyContext ctx;
    ctx.config = config;
    ctx.seed = 3;
    auto a = make_policy("ssr", ctx);
    auto b = make_policy("ssr", ctx);
    a->reset({"toilet", "find a toilet"});
    b->reset({"toilet", "find a toilet"});
    const RunResult ra = simulate(*a, world, {-1.5, 0.5, 0.0}, 200);
    const RunResult rb = simulate(*b, world, {-1.5, 0.5, 0.0}, 200);
    EXPECT_GT(ra.max_x, 4.0) << kv << " never went through the door; last reason: " << ra.reason;
    EXPECT_EQ(ra.final_pose, rb.final_pose) << kv;
    EXPECT_EQ(ra.reason, rb.reason) << kv;
  }
}

// The goal each command drives to (the path's last waypoint), over `steps` cycles from `start`.
std::vector<Vec2> goals_over(Policy& policy, const MiniWorld& world, Pose2 pose, int steps) {
  std::vector<Vec2> goals;
  for (int k = 0; k < steps; ++k) {
    const Command c = policy.step(world.observe(0.5 * k, pose));
    if (c.stop) break;
    if (!c.path.empty()) goals.push_back(c.path.back());
    pose = drive(pose, c.path);
  }
  return goals;
}

int goal_changes(const std::vector<Vec2>& goals) {
  int n = 0;
  for (std::size_t k = 1; k < goals.size(); ++k) n += distance(goals[k], goals[k - 1]) > 0.3 ? 1 : 0;
  return n;
}

TEST(SsrPolicy, CommitmentKeepsTheExplorationGoal) {
  const MiniWorld world = room_with_exit();
  auto run = [&](const char* commit) {
    YAML::Node config;
    apply_override(config, std::string("commit_to_goal=") + commit);
    apply_override(config, "focus_target_region=false");  // region switches would move the goal too
    PolicyContext ctx;
    ctx.config = config;
    auto policy = make_policy("ssr_geometric", ctx);
    policy->reset({"toilet", "find a toilet"});
    const auto goals = goals_over(*policy, world, {-1.5, 0.5, 0.0}, 30);
    return std::make_pair(goal_changes(goals), policy->stats().counters["goals_kept"]);
  };
  const auto [kept_changes, kept] = run("true");
  const auto [free_changes, free_kept] = run("false");
  EXPECT_GT(kept, 10);
  EXPECT_EQ(free_kept, 0);
  // Fresh random samples every cycle move the goal almost every cycle without commitment.
  EXPECT_LT(kept_changes, free_changes);
  EXPECT_LE(kept_changes, 8);
}

TEST(SsrPolicy, VerifiesASingleSightingThenRejectsItOnALook) {
  // One confident "toilet" detection 2 m ahead at cycle 0 and never again (a false positive).
  const MiniWorld world = room_with_exit();
  auto policy = make_policy("ssr", PolicyContext{});
  policy->reset({"toilet", "find a toilet"});
  Pose2 pose{-1.5, 0.5, 0.0};
  Observation first = world.observe(0.0, pose);
  first.detections.push_back({"toilet", 0.9, {0.5, 0.5, 0.4}, 400});
  Command c = policy->step(first);
  EXPECT_EQ(c.reason.rfind("verify: ", 0), 0u) << c.reason;
  ASSERT_FALSE(c.path.empty());
  EXPECT_LE(distance(c.path.back(), {0.5, 0.5}), 2.1);
  for (int k = 1; k < 60 && policy->stats().counters["candidates_rejected"] == 0; ++k) {
    pose = drive(pose, c.path);
    c = policy->step(world.observe(0.5 * k, pose));
  }
  EXPECT_EQ(policy->stats().counters["candidates_rejected"], 1);
  EXPECT_EQ(c.reason.find("verify"), std::string::npos) << c.reason;  // exploring again
  EXPECT_FALSE(c.stop);
}

// A look-alike: from afar a laundry hamper reads "toilet", from within 2.5 m "laundry_hamper" (a
// look-alike of a toilet in the knowledge base). The stop decision of every planner looks again
// from close by and rejects it, with or without a sink beside it, and explores on: it never stops
// there as the goal, only (the house explored, no other candidate) as the last resort; a real
// toilet (it stays "toilet" up close) is approached and the robot stops there, as found.
struct LookAlikeRun {
  RunResult run;
  long long rejected = 0;  ///< candidates_rejected
};

LookAlikeRun run_look_alike(const std::string& planner, const std::vector<std::string>& overrides, bool sink,
                            const std::string& up_close) {
  MiniWorld world = room_with_exit();
  world.target = Vec3{-2.0, -2.2, 0.4};
  world.sink_beside_target = sink;
  world.label_up_close = up_close;
  YAML::Node config;
  for (const auto& kv : overrides) apply_override(config, kv);
  PolicyContext ctx;
  ctx.config = config;
  auto policy = make_policy(planner, ctx);
  policy->reset({"toilet", "I need a toilet"});
  LookAlikeRun out;
  out.run = simulate(*policy, world, {1.5, 1.5, M_PI}, 300);
  out.rejected = policy->stats().counters["candidates_rejected"];
  return out;
}

TEST(SsrPolicy, TheStopDecisionRejectsALookAlikeUpCloseInEveryPlanner) {
  const Vec2 object{-2.0, -2.2};
  for (const char* planner : {"ssr", "tare", "frontier", "dwfe"}) {
    std::vector<std::string> keys;
    if (std::string(planner) == "ssr" || std::string(planner) == "tare") keys.push_back("camera_coverage=surfaces");
    for (const bool sink : {false, true}) {
      const LookAlikeRun fooled = run_look_alike(planner, keys, sink, "laundry_hamper");
      EXPECT_GE(fooled.rejected, 1) << planner << " sink " << sink;
      EXPECT_EQ(fooled.run.reason.find("goal reached"), std::string::npos) << planner << " sink " << sink;
      if (fooled.run.stopped && distance(fooled.run.final_pose.position(), object) <= 1.0) {
        EXPECT_EQ(fooled.run.reason.find("best candidate reached"), 0u) << planner << " sink " << sink << ": "
                                                                        << fooled.run.reason;
      }
    }
    const RunResult real = run_look_alike(planner, keys, true, "").run;
    EXPECT_TRUE(real.stopped && distance(real.final_pose.position(), object) <= 1.0) << planner << ": " << real.reason;
    EXPECT_NE(real.reason.find("goal reached: toilet"), std::string::npos) << planner << ": " << real.reason;
  }
}

}  // namespace
}  // namespace ssr::planning::ssr_planner
