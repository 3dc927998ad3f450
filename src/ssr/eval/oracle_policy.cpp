// SPDX-License-Identifier: Apache-2.0
#include "ssr/eval/oracle_policy.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <queue>
#include <tuple>
#include <unordered_set>

#include "ssr/core/error.hpp"

namespace ssr::eval {
namespace {

constexpr double kMaxCarrotArc = 6.0;  // metres of path searched for the carrot
constexpr int kEscapeHeadings = 24;    // fan of headings tried when wedged
// Discrete action search: poses closer than kStateCell (m) with the same heading are one state;
// at most kMaxExpansions states per cycle (about 60 m of straight path).
constexpr double kStateCell = 0.05;
constexpr int kMaxExpansions = 6000;

// The robot drops waypoints within its tolerance and drives straight at the next one, which near
// a corner can cut through it. So the oracle leads with the farthest point along its path that is
// in straight-line sight (samples every grid cell along the polyline), then the rest of the path.
std::vector<Vec2> carrot_path(const sim::GeodesicField& field, const Vec2& here, const std::vector<Vec2>& path,
                              double waypoint_tolerance, double escape_distance) {
  const sim::NavGrid& grid = field.grid();
  if (path.size() < 2) return path;
  const double step = grid.resolution();
  Vec2 carrot = here;
  std::size_t next = path.size();  // index of the first path point after the carrot
  // Not only the contiguous prefix: the grid's line of sight is conservative right next to walls,
  // so a nearer sample may fail while a farther one is clear.
  double arc = 0;
  for (std::size_t i = 1; i < path.size() && arc <= kMaxCarrotArc; ++i) {
    const Vec2 a = path[i - 1], b = path[i];
    const double len = distance(a, b);
    const int samples = std::max(1, static_cast<int>(std::ceil(len / step)));
    for (int k = 1; k <= samples; ++k) {
      const Vec2 p = a + (b - a) * (static_cast<double>(k) / samples);
      if (!grid.line_of_sight(here, p)) continue;
      carrot = p;
      next = k == samples ? i + 1 : i;
    }
    arc += len;
  }
  std::vector<Vec2> out{carrot};
  for (std::size_t i = next; i < path.size(); ++i) out.push_back(path[i]);
  if (distance(carrot, here) > waypoint_tolerance || next >= path.size()) return out;
  // Wedged at a corner: nothing in sight beyond the robot's waypoint tolerance (the grid's line
  // of sight is conservative on cell boundaries). Take the short visible step, in a fan of
  // headings, that lowers the distance to the goal most, then replan.
  std::optional<Vec2> best;
  double best_value = field.distance(here);
  for (int k = 0; k < kEscapeHeadings; ++k) {
    const double a = 2.0 * M_PI * k / kEscapeHeadings;
    const Vec2 q = here + Vec2{std::cos(a), std::sin(a)} * escape_distance;
    if (!grid.line_of_sight(here, q)) continue;
    const double value = field.distance(q);
    if (value < best_value) {
      best_value = value;
      best = q;
    }
  }
  if (best) return {*best};
  return out;
}

}  // namespace


OracleOptions OracleOptions::for_robot(const sim::RobotOptions& robot) {
  OracleOptions o;
  o.waypoint_tolerance = robot.waypoint_tolerance;
  o.nudge = std::max(o.nudge, robot.waypoint_tolerance + 0.05);
  if (robot.actions == sim::ActionSpace::kDiscrete && !robot.allow_sliding) o.discrete_robot = robot;
  return o;
}

std::optional<Vec2> OraclePolicy::best_discrete_step(const Pose2& pose) const {
  const sim::RobotOptions& robot = *options_.discrete_robot;
  const double turn = robot.max_turn_deg * M_PI / 180.0;
  const int headings = std::max(1, static_cast<int>(std::lround(2.0 * M_PI / turn)));
  // A* over the robot's own actions: states are poses reached by simulated steps (a probe robot
  // with the real one's options, so blocked steps end where the real robot's would), keyed on a
  // kStateCell grid and the heading index; every action costs one step; h = steps to cover the
  // remaining geodesic distance at max_step per step.
  struct Node {
    Pose2 pose;
    int heading = 0;       // turns from the current heading, mod headings
    int steps = 0;
    int first_action = -1;  // 0 forward, 1 left, 2 right
    double f = 0;
  };
  auto h = [&](const Vec2& p) { return field_->distance(p) / robot.max_step; };
  // A state is its kStateCell cell and heading; the set compares whole keys, so two states whose
  // hashes collide stay apart.
  auto key = [&](const Vec2& p, int heading) {
    return std::tuple{static_cast<std::int64_t>(std::floor(p.x / kStateCell)),
                      static_cast<std::int64_t>(std::floor(p.y / kStateCell)), heading};
  };
  using StateKey = decltype(key(Vec2{}, 0));
  struct StateHash {
    std::size_t operator()(const StateKey& k) const {
      const auto [ix, iy, heading] = k;
      return static_cast<std::size_t>((ix * 73856093) ^ (iy * 19349663) ^ (static_cast<std::int64_t>(heading) * 83492791));
    }
  };
  auto worse = [](const Node& a, const Node& b) { return a.f > b.f; };
  std::priority_queue<Node, std::vector<Node>, decltype(worse)> open(worse);
  std::unordered_set<StateKey, StateHash> closed;
  open.push({pose, 0, 0, -1, h(pose.position())});
  std::optional<Node> nearest;
  for (int expanded = 0; !open.empty() && expanded < kMaxExpansions; ++expanded) {
    const Node n = open.top();
    open.pop();
    if (!closed.insert(key(n.pose.position(), n.heading)).second) continue;
    const double to_go = field_->distance(n.pose.position());
    if (n.first_action >= 0 && (!nearest || to_go < field_->distance(nearest->pose.position()))) nearest = n;
    if (to_go <= options_.stop_distance && n.first_action >= 0) break;
    for (int action = 0; action < 3; ++action) {
      Node next = n;
      next.steps = n.steps + 1;
      next.first_action = n.first_action >= 0 ? n.first_action : action;
      if (action == 0) {
        sim::Robot probe(field_->grid(), n.pose, robot);
        if (!probe.act(sim::Action::kMoveForward).moved) continue;
        next.pose = probe.pose();
      } else {
        const int dir = action == 1 ? 1 : -1;
        next.pose.yaw = wrap_angle(n.pose.yaw + dir * turn);
        next.heading = ((n.heading + dir) % headings + headings) % headings;
      }
      next.f = next.steps + h(next.pose.position());
      open.push(next);
    }
  }
  if (!nearest || !(field_->distance(nearest->pose.position()) < field_->distance(pose.position()))) return std::nullopt;
  // A waypoint the follower turns to (90 degrees off: one turn) or drives at (straight ahead, far
  // enough that it is not dropped before the step).
  const double ahead = robot.max_step + robot.waypoint_tolerance + 0.25;
  const double yaw = pose.yaw + (nearest->first_action == 1 ? M_PI / 2 : nearest->first_action == 2 ? -M_PI / 2 : 0.0);
  return pose.position() + Vec2{std::cos(yaw), std::sin(yaw)} * ahead;
}

OraclePolicy::OraclePolicy(std::shared_ptr<const sim::GeodesicField> goal_field, OracleOptions options)
    : field_(std::move(goal_field)), options_(options) {
  if (!field_) throw Error("oracle: no goal field");
}

void OraclePolicy::reset(const Goal&) { cycles_ = 0; }

Command OraclePolicy::step(const Observation& obs) {
  ++cycles_;
  Command c;
  const Vec2 here = obs.pose.position();
  const double d = field_->distance(here);
  if (!std::isfinite(d)) {
    c.stop = true;
    c.reason = "oracle: goal unreachable from here";
    return c;
  }
  if (d <= options_.stop_distance) {
    c.stop = true;
    c.reason = "oracle: on a goal view cell";
    return c;
  }
  if (options_.discrete_robot) {
    if (const auto step = best_discrete_step(obs.pose)) {
      ++action_searches_;
      c.path = {*step};
      c.reason = "oracle: best forward step, " + std::to_string(d) + " m to go";
      return c;
    }
  }
  c.path = carrot_path(*field_, here, field_->shortest_path(here), options_.waypoint_tolerance, options_.nudge);
  // The robot drops waypoints within its tolerance; if that would leave nothing while still off
  // the goal cells, aim a little beyond the last one so it keeps moving.
  if (c.path.size() == 1 && distance(c.path.back(), here) <= options_.waypoint_tolerance) {
    const Vec2 last = c.path.back();
    const Vec2 dir = last - here;
    const double n = dir.norm();
    c.path = {n > 1e-9 ? last + dir * (options_.nudge / n) : last + Vec2{options_.nudge, 0}};
  }
  c.reason = "oracle: shortest path, " + std::to_string(d) + " m to go";
  return c;
}

planning::PlannerStats OraclePolicy::stats() const {
  planning::PlannerStats s;
  s.counters["cycles"] = cycles_;
  s.counters["action_searches"] = action_searches_;
  return s;
}

}  // namespace ssr::eval
