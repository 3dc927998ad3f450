// SPDX-License-Identifier: Apache-2.0
#include "ssr/planning/stop_decision.hpp"

#include <cmath>
#include <cstdio>
#include <limits>

#include "ssr/core/error.hpp"

namespace ssr::planning {
namespace {

constexpr double kMinViewDistance = 0.6;   // m: a verification spot this close sees the object's top only
constexpr int kSpeedWarmupCycles = 10;     // cycles before the robot's own speed estimate is used
constexpr double kMinSpeed = 0.05;         // m per cycle: floor of that estimate
constexpr double kPathSlack = 1.3;         // paths are followed with turns: cycles = slack · metres / speed

}  // namespace

bool StopOptions::is_valid(std::string* error) const {
  if (!goal.is_valid(error) || !evidence.is_valid(error)) return false;
  auto fail = [&](const std::string& m) {
    if (error) *error = m;
    return false;
  };
  if (!(confirm_belief > 0.5 && confirm_belief < 1)) return fail("confirm_belief must be in (0.5, 1)");
  if (!(reject_belief > 0 && reject_belief < 0.5)) return fail("reject_belief must be in (0, 0.5)");
  if (!(reconsider_margin >= 0 && reconsider_margin <= 20)) return fail("reconsider_margin must be in [0, 20]");
  if (!(verify_distance >= 0 && std::isfinite(verify_distance))) return fail("verify_distance must be >= 0");
  if (verify_views < 1) return fail("verify_views must be >= 1");
  if (verify_timeout_cycles < verify_views) return fail("verify_timeout_cycles must be >= verify_views");
  if (budget_reserve_cycles < 0) return fail("budget_reserve_cycles must be >= 0");
  if (!(budget_min_belief >= 0 && budget_min_belief <= 1)) return fail("budget_min_belief must be in [0, 1]");
  if (!(rejected_min_belief >= 0 && rejected_min_belief <= 1)) return fail("rejected_min_belief must be in [0, 1]");
  if (stuck_cycles < 2) return fail("stuck_cycles must be >= 2");
  if (!(stuck_distance > 0 && stuck_distance <= 5)) return fail("stuck_distance must be in (0, 5] m");
  if (look_around_turns < 0) return fail("look_around_turns must be >= 0");
  return true;
}

StopOptions read_stop_options(ConfigReader& reader) {
  StopOptions o;
  o.goal = read_goal_rule_options(reader);
  o.evidence = read_evidence_options(reader);
  reader.get("confirm_belief", o.confirm_belief);
  reader.get("reject_belief", o.reject_belief);
  reader.get("reconsider_margin", o.reconsider_margin);
  reader.get("verify_sightings", o.verify_sightings);
  reader.get("verify_distance", o.verify_distance);
  reader.get("verify_views", o.verify_views);
  reader.get("verify_timeout_cycles", o.verify_timeout_cycles);
  reader.get("budget_reserve_cycles", o.budget_reserve_cycles);
  reader.get("budget_min_belief", o.budget_min_belief);
  reader.get("rejected_min_belief", o.rejected_min_belief);
  reader.get("stuck_cycles", o.stuck_cycles);
  reader.get("stuck_distance", o.stuck_distance);
  reader.get("look_around_turns", o.look_around_turns);
  reader.get("squeeze_through_gaps", o.squeeze_through_gaps);
  std::string error;
  if (!o.is_valid(&error)) throw Error(reader.source() + ": " + error);
  return o;
}

namespace {
// A virtual obstacle never covers the cells the robot stands on: its own next plan starts there.
bool on_footprint(const mapping::OccupancyGrid& grid, const CellIndex& c, const Vec2& robot, double robot_radius) {
  return distance(grid.to_world(c), robot) <= robot_radius + grid.resolution() / 2;
}
}  // namespace

bool StuckWatchdog::update(const Vec2& robot, const std::vector<Vec2>& path, mapping::OccupancyGrid& grid,
                           double robot_radius, int cycles, double min_distance) {
  recent_.push_back(robot);
  if (static_cast<int>(recent_.size()) > cycles) recent_.erase(recent_.begin());
  if (static_cast<int>(recent_.size()) < cycles || path.empty()) return false;
  for (const auto& p : recent_) {
    if (distance(p, recent_.front()) > min_distance) return false;
  }
  const double res = grid.resolution();
  for (const auto& w : path) {
    const double d = distance(w, robot);
    if (d <= res) continue;
    const Vec2 centre = robot + (w - robot) / d * (robot_radius + 1.5 * res);
    const CellIndex c = grid.to_index(centre);
    Obstacle obstacle{robot, {}};
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dx = -1; dx <= 1; ++dx) {
        const CellIndex v{c.x + dx, c.y + dy};
        if (on_footprint(grid, v, robot, robot_radius)) continue;
        grid.set_cell(v, mapping::CellState::kOccupied);
        obstacle.cells.push_back(v);
      }
    }
    held_.push_back(std::move(obstacle));
    break;
  }
  recent_.clear();
  return true;
}

void StuckWatchdog::hold_obstacles(const Vec2& robot, mapping::OccupancyGrid& grid, double robot_radius,
                                   int cycles, double max_distance) {
  std::erase_if(held_, [&](const Obstacle& o) {
    return o.held_cycles >= cycles || distance(o.marked_at, robot) > max_distance;
  });
  for (auto& o : held_) {
    ++o.held_cycles;
    for (const auto& c : o.cells) {
      if (on_footprint(grid, c, robot, robot_radius)) continue;
      grid.set_cell(c, mapping::CellState::kOccupied);  // evidence back to full
    }
  }
}

StopDecision::StopDecision(StopOptions options, std::shared_ptr<reasoning::Reasoner> reasoner,
                           const SensorDescription& sensor, EpisodeBudget budget)
    : options_(options),
      budget_(budget),
      evidence_(options_.evidence, options_.goal, CameraModel{sensor.camera_range, sensor.camera_fov_deg},
                std::move(reasoner)) {
  std::string error;
  if (!options_.is_valid(&error)) throw Error("stop decision options: " + error);
  if (budget_.cycles < 0 || !(budget_.seconds >= 0)) throw Error("stop decision: the episode budget must be >= 0");
}

void StopDecision::reset(const Goal& goal) {
  goal_ = goal;
  evidence_.reset(goal.category);
  watchdog_.reset();
  squeeze_.reset();
  cycle_ = 0;
  time_ = first_time_ = 0;
  travelled_ = 0;
  last_position_.reset();
  verification_.reset();
  heading_for_.reset();
  final_.reset();
  no_path_cycles_ = 0;
  look_around_left_ = options_.look_around_turns;
  mode_.clear();
  counters_.clear();
}

void StopDecision::observe(const Observation& obs, const mapping::OccupancyGrid& grid) {
  const Vec2 robot = obs.pose.position();
  if (last_position_) travelled_ += distance(*last_position_, robot);
  else first_time_ = obs.time;
  last_position_ = robot;
  time_ = obs.time;
  evidence_.observe(obs, grid, cycle_++);
  if (verification_ && verification_->inspecting) {
    const auto& c = evidence_.candidates()[verification_->candidate];
    if (evidence_.in_view(obs.pose, c.position, grid)) ++verification_->views;
  }
  update_states();
}

bool StopDecision::trusted(const TargetCandidate& c) const {
  return !c.rejected && c.belief() >= options_.confirm_belief;
}

bool StopDecision::doubtful(const TargetCandidate& c) const {
  return !c.rejected && c.belief() > options_.reject_belief && c.belief() < options_.confirm_belief;
}

void StopDecision::reject(std::size_t i, const char* counter) {
  auto& c = evidence_.candidate(i);
  c.rejected = true;
  c.rejected_at = c.log_odds;
  ++counters_["candidates_rejected"];
  if (counter) ++counters_[counter];
  if (verification_ && verification_->candidate == i) verification_.reset();
  if (heading_for_ == i) heading_for_.reset();
  if (final_ == i) final_.reset();  // a rejected candidate is nobody's last resort
}

void StopDecision::update_states() {
  for (std::size_t i = 0; i < evidence_.candidates().size(); ++i) {
    auto& c = evidence_.candidate(i);
    if (!c.rejected && c.belief() <= options_.reject_belief) {
      reject(i, nullptr);
    } else if (c.rejected && c.belief() >= options_.confirm_belief &&
               c.log_odds >= c.rejected_at + options_.reconsider_margin) {
      c.rejected = false;  // new evidence raised it
      ++counters_["candidates_reconsidered"];
    }
  }
}

std::optional<std::size_t> StopDecision::nearest_trusted(const Vec2& robot) const {
  std::optional<std::size_t> best;
  double best_distance = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < evidence_.candidates().size(); ++i) {
    const auto& c = evidence_.candidates()[i];
    const double d = distance(c.position, robot);
    if (trusted(c) && d < best_distance) {
      best_distance = d;
      best = i;
    }
  }
  return best;
}

std::optional<std::size_t> StopDecision::best_supported() const {
  auto best_of = [&](bool rejected, double min_belief) {
    std::optional<std::size_t> best;
    for (std::size_t i = 0; i < evidence_.candidates().size(); ++i) {
      const auto& c = evidence_.candidates()[i];
      if (c.rejected != rejected || c.belief() < min_belief) continue;
      if (rejected && c.unreachable) continue;  // a reconsidered candidate counts again
      if (!best || c.log_odds > evidence_.candidates()[*best].log_odds) best = i;
    }
    return best;
  };
  if (const auto best = best_of(false, options_.budget_min_belief)) return best;
  return best_of(true, options_.rejected_min_belief);
}

std::optional<Vec2> StopDecision::target() const {
  const auto i = verification_ ? std::optional<std::size_t>(verification_->candidate) : heading_for_;
  if (!i || *i >= evidence_.candidates().size()) return std::nullopt;
  return evidence_.candidates()[*i].position;
}

std::string StopDecision::describe(const TargetCandidate& c) const {
  char buf[200];
  std::snprintf(buf, sizeof buf, "%s, belief %.2f (%d detections, %d viewing directions, %d misses",
                goal_.category.c_str(), c.belief(), c.detections, c.directions(), c.misses);
  std::string s = buf;
  if (const auto other = c.looked_like(); !other.empty())
    s += ", also seen as " + other + " " + std::to_string(c.other_labels.at(other)) + "x";
  return s + ")";
}

Command StopDecision::command(std::vector<Vec2> path, std::string reason, std::string mode) {
  mode_ = std::move(mode);
  return Command{std::move(path), false, std::move(reason)};
}

std::optional<Command> StopDecision::arrived(const Vec2& robot) {
  auto stop_at = [&](std::size_t i, const char* what) -> std::optional<Command> {
    const auto& c = evidence_.candidates()[i];
    const double d = distance(robot, c.position);
    if (d > options_.goal.reach()) return std::nullopt;
    char buf[80];
    std::snprintf(buf, sizeof buf, ", %.2f m away", d);
    mode_ = "done";
    ++counters_["stops_found"];
    return Command{{}, true, std::string(what) + describe(c) + buf, StopKind::kFound};
  };
  if (const auto i = nearest_trusted(robot)) {
    if (auto c = stop_at(*i, "goal reached: ")) return c;
  }
  if (final_ && *final_ < evidence_.candidates().size()) return stop_at(*final_, "best candidate reached: ");
  return std::nullopt;
}

bool StopDecision::stuck(const Vec2& robot, const std::vector<Vec2>& path, mapping::OccupancyGrid& grid,
                         double robot_radius) {
  watchdog_.hold_obstacles(robot, grid, robot_radius, options_.stuck_cycles, options_.stuck_distance);
  if (mode_ == "look") {  // the last command turned the robot in place
    turned_in_place();
    return false;
  }
  const bool s = watchdog_.update(robot, path, grid, robot_radius, options_.stuck_cycles, options_.stuck_distance);
  if (s) ++counters_["stuck_events"];
  return s;
}

bool StopDecision::budget_low(const Vec2& robot, const mapping::DistanceField& field,
                              const mapping::OccupancyGrid& grid, const Vec2& target) const {
  if (cycle_ < kSpeedWarmupCycles || (budget_.cycles <= 0 && budget_.seconds <= 0)) return false;
  double left = std::numeric_limits<double>::infinity();
  if (budget_.cycles > 0) left = budget_.cycles - cycle_;
  if (budget_.seconds > 0 && time_ > first_time_) {
    const double period = (time_ - first_time_) / (cycle_ - 1);
    left = std::min(left, (budget_.seconds - time_) / period);
  }
  const auto cell = approach_cell(grid, field, target, options_.goal);
  const auto metres = cell ? field.distance(*cell) : std::nullopt;
  const double to_go = metres ? *metres : distance(robot, target);
  const double speed = std::max(kMinSpeed, travelled_ / cycle_);
  return left <= kPathSlack * to_go / speed + options_.budget_reserve_cycles;
}

std::optional<Command> StopDecision::go_to(std::size_t i, const Vec2& robot, const mapping::OccupancyGrid& grid,
                                           const mapping::DistanceField& field, const std::string& mode,
                                           const std::string& why) {
  const auto& c = evidence_.candidates()[i];
  const auto a = approach_target(grid, field, robot, c.position, options_.goal);
  if (a.stop || !a.path.empty()) {
    no_path_cycles_ = 0;
    heading_for_ = i;
    ++counters_[mode + "_plans"];
    if (a.stop) return arrived(robot);
    return command(a.path, why + describe(c), mode);
  }
  if (++no_path_cycles_ >= options_.goal.give_up_cycles) {
    no_path_cycles_ = 0;
    if (!c.rejected) {
      reject(i, "targets_abandoned");
    } else {  // a rejected candidate as the last resort: dropped for good
      evidence_.candidate(i).unreachable = true;
      if (final_ == i) final_.reset();
    }
  }
  return std::nullopt;
}

std::optional<Command> StopDecision::take_over(const Pose2& pose, const mapping::OccupancyGrid& grid,
                                               const mapping::DistanceField& field) {
  const Vec2 robot = pose.position();
  mode_.clear();
  if (const auto i = nearest_trusted(robot)) {
    verification_.reset();
    if (auto c = go_to(*i, robot, grid, field, "approach", "approach: ")) return c;
  }
  if (const auto best = best_supported(); best && !final_) {
    if (budget_low(robot, field, grid, evidence_.candidates()[*best].position)) {
      final_ = best;
      ++counters_["budget_stops"];
    }
  }
  if (final_) {
    if (auto c = go_to(*final_, robot, grid, field, "budget", "budget running out: best candidate ")) return c;
  }
  if (verification_) return verify(pose, grid, field, std::numeric_limits<double>::infinity(), false);
  return verify(pose, grid, field, options_.verify_distance, false);
}

std::optional<Command> StopDecision::last_resort(const Pose2& pose, const mapping::OccupancyGrid& grid,
                                                 const mapping::DistanceField& field, bool frontiers_left) {
  if (auto v = verify(pose, grid, field, std::numeric_limits<double>::infinity(), true)) return v;
  if (look_around_left_ > 0 && frontiers_left) {
    // A waypoint square to the left, placed anew each cycle: every robot turns toward it and
    // none gets aligned. A narrow camera that cannot see the floor near the robot leaves its
    // surroundings unknown until it has looked around.
    --look_around_left_;
    ++counters_["look_around_turns"];
    const double left = pose.yaw + 0.5 * M_PI;
    return command({pose.position() + Vec2{std::cos(left), std::sin(left)}},
                   "looking around: no reachable exploration target", "look");
  }
  return std::nullopt;
}

std::optional<Command> StopDecision::squeeze(const Pose2& pose, const mapping::OccupancyGrid& grid,
                                             bool frontiers_left) {
  if (!frontiers_left || !options_.squeeze_through_gaps) return std::nullopt;
  auto s = squeeze_.next(pose.position(), grid);
  if (!s) return std::nullopt;
  ++counters_["squeeze_plans"];
  char why[120];
  std::snprintf(why, sizeof why, "squeeze: frontier (%.1f, %.1f) through a gap only the bare robot radius fits",
                s->target.x, s->target.y);
  return command(std::move(s->path), why, "squeeze");
}

Command StopDecision::final_command(const Pose2& pose, const mapping::OccupancyGrid& grid,
                                    const mapping::DistanceField& field, const std::string& why) {
  const Vec2 robot = pose.position();
  if (!final_) final_ = best_supported();
  if (final_) {
    if (auto c = go_to(*final_, robot, grid, field, "last_candidate", "nothing left to explore: best candidate "))
      return *c;
  }
  mode_ = "done";
  ++counters_["stops_given_up"];
  return Command{{}, true, why, StopKind::kGiveUp};
}

// A cell within close_look_distance of the candidate, in line of sight, preferably from a viewing
// direction that has not seen it yet; the nearest one the robot's field reached.
std::optional<CellIndex> StopDecision::view_cell(const TargetCandidate& c, const mapping::OccupancyGrid& grid,
                                                 const mapping::DistanceField& field) const {
  if (!field.valid()) return std::nullopt;
  const double far = options_.goal.close_look_distance;
  const double near = std::min(kMinViewDistance, 0.5 * far);
  auto ok = [&](const CellIndex& cell, bool new_direction) {
    const Vec2 p = grid.to_world(cell);
    const double d = distance(p, c.position);
    if (d < near || d > far) return false;
    if (new_direction && !evidence_.new_direction(c, p)) return false;
    return evidence_.line_of_sight(p, c.position, grid);
  };
  if (auto cell = field.nearest_reached([&](const CellIndex& x) { return ok(x, true); })) return cell;
  return field.nearest_reached([&](const CellIndex& x) { return ok(x, false); });
}

std::optional<Command> StopDecision::verify(const Pose2& pose, const mapping::OccupancyGrid& grid,
                                            const mapping::DistanceField& field, double max_distance,
                                            bool last_resort) {
  if (!options_.verify_sightings) return std::nullopt;
  const Vec2 robot = pose.position();
  if (verification_ && !doubtful(evidence_.candidates()[verification_->candidate])) verification_.reset();
  if (!verification_) {
    // The most likely doubtful candidate first.
    std::optional<std::size_t> pick;
    for (std::size_t i = 0; i < evidence_.candidates().size(); ++i) {
      const auto& c = evidence_.candidates()[i];
      if (doubtful(c) && (!pick || c.log_odds > evidence_.candidates()[*pick].log_odds)) pick = i;
    }
    if (!pick) return std::nullopt;
    const auto cell = view_cell(evidence_.candidates()[*pick], grid, field);
    const auto d = cell ? field.distance(*cell) : std::nullopt;
    if (!d) {
      if (last_resort) reject(*pick, "candidates_unverifiable");
      return std::nullopt;
    }
    if (*d > max_distance) return std::nullopt;
    verification_ = Verification{*pick, *cell, false, 0, cycle_};
    ++counters_["verify_plans"];
  }
  auto& v = *verification_;
  const std::size_t index = v.candidate;
  const auto& c = evidence_.candidates()[index];
  const Vec2 spot = grid.to_world(v.view);
  if (!v.inspecting && distance(robot, spot) <= std::max(0.3, 2 * grid.resolution())) v.inspecting = true;
  if (v.inspecting && distance(robot, c.position) > options_.goal.close_look_distance + 0.5) v.inspecting = false;
  const bool timed_out = cycle_ - v.started > options_.verify_timeout_cycles;
  if ((v.inspecting && v.views >= options_.verify_views) || timed_out) {
    // Looked from close by (or could not): the belief as it stands decides.
    verification_.reset();
    if (trusted(c)) {
      ++counters_["candidates_verified"];
      return go_to(index, robot, grid, field, "approach", "verified: approach ");
    }
    reject(index, timed_out ? "verifications_timed_out" : "candidates_rejected_after_look");
    return std::nullopt;
  }
  if (v.inspecting) {
    // Face the candidate; hold still once it is in view.
    if (evidence_.in_view(pose, c.position, grid)) return command({}, "verify: looking at " + describe(c), "inspect");
    return command({c.position}, "verify: turning toward " + describe(c), "inspect");
  }
  auto path = field.path_to(grid, v.view);
  if (!path) {
    // The spot is no longer reachable: find another next cycle.
    verification_.reset();
    return std::nullopt;
  }
  char buf[48];
  std::snprintf(buf, sizeof buf, "verify: a view from %.1f m of ", distance(spot, c.position));
  return command(std::move(*path), buf + describe(c), "verify");
}

void add_stop_layers(const StopDecision& stop, PlannerSnapshot& snapshot) {
  auto& layer = snapshot.points["goal_sightings"];
  for (const auto& c : stop.evidence().candidates()) layer.push_back({c.position, c.belief()});
}

}  // namespace ssr::planning
