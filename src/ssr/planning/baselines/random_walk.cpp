// SPDX-License-Identifier: Apache-2.0
#include "ssr/planning/baselines/random_walk.hpp"

#include "ssr/core/error.hpp"
#include "ssr/reasoning/reasoner.hpp"

namespace ssr::planning {

bool RandomWalkOptions::is_valid(std::string* error) const {
  if (!explorer.is_valid(error)) return false;
  if (!(min_goal_distance >= 0)) {
    if (error) *error = "min_goal_distance must be >= 0";
    return false;
  }
  if (max_leg_cycles < 1) {
    if (error) *error = "max_leg_cycles must be >= 1";
    return false;
  }
  return true;
}

RandomWalkOptions read_random_walk_options(const YAML::Node& config, const std::string& source) {
  // The explorer keys are shared with `frontier`, but for the frontiers' and the blacklist's: a
  // random walk has neither.
  YAML::Node explorer = config && config.IsMap() ? YAML::Clone(config) : YAML::Node(YAML::NodeType::Map);
  RandomWalkOptions o;
  if (explorer["min_goal_distance"]) {
    o.min_goal_distance = explorer["min_goal_distance"].as<double>();
    explorer.remove("min_goal_distance");
  }
  if (explorer["max_leg_cycles"]) {
    o.max_leg_cycles = explorer["max_leg_cycles"].as<int>();
    explorer.remove("max_leg_cycles");
  }
  o.explorer = read_explorer_options(explorer, source, FrontierKeys::kNotRead);
  std::string error;
  if (!o.is_valid(&error)) throw Error(source + ": " + error);
  return o;
}

RandomWalkPolicy::RandomWalkPolicy(RandomWalkOptions options, std::uint64_t seed,
                                   std::shared_ptr<reasoning::Reasoner> reasoner, const SensorDescription& sensor,
                                   EpisodeBudget budget)
    : options_(std::move(options)),
      seed_(seed),
      rng_(seed),
      stop_(options_.explorer.stop, std::move(reasoner), sensor, budget) {
  std::string error;
  if (!options_.is_valid(&error)) throw Error("random options: " + error);
  grid_ = std::make_unique<mapping::OccupancyGrid>(options_.explorer.occupancy);
}

void RandomWalkPolicy::reset(const Goal& goal) {
  rng_ = Rng(seed_);
  grid_ = std::make_unique<mapping::OccupancyGrid>(options_.explorer.occupancy);
  stop_.reset(goal);
  target_.reset();
  path_.clear();
  leg_cycles_ = 0;
  mode_ = "explore";
  stats_ = {};
}

Command RandomWalkPolicy::step(const Observation& obs) {
  ++stats_.counters["cycles"];
  const auto& ex = options_.explorer;
  const Vec2 robot = obs.pose.position();
  grid_->integrate(obs.lidar_origin, obs.lidar_world);
  grid_->mark_free_disc(robot, ex.occupancy.robot_radius);
  stop_.observe(obs, *grid_);
  auto take = [&](Command c) {
    mode_ = stop_.mode();
    path_ = c.path;
    return c;
  };
  if (auto c = stop_.arrived(robot)) return take(*c);
  const bool stuck = stop_.stuck(robot, path_, *grid_, ex.occupancy.robot_radius);
  mapping::DistanceFieldOptions df;
  df.max_distance = ex.search_distance;
  field_.compute(*grid_, robot, df);
  if (auto c = stop_.take_over(obs.pose, *grid_, field_)) return take(*c);

  Command command;

  mode_ = "explore";
  ++leg_cycles_;
  const bool arrived = target_ && distance(grid_->to_world(*target_), robot) <= 2 * grid_->resolution();
  const bool unreachable = target_ && !field_.distance(*target_);
  if (!target_ || arrived || unreachable || stuck || leg_cycles_ > options_.max_leg_cycles) {
    target_.reset();
    leg_cycles_ = 0;
    std::vector<CellIndex> candidates;
    for (const auto& c : field_.reached()) {
      const auto d = field_.distance(c);
      if (d && *d >= options_.min_goal_distance) candidates.push_back(c);
    }
    if (candidates.empty()) candidates = field_.reached();
    if (!candidates.empty()) target_ = candidates[rng_.below(candidates.size())];
    ++stats_.counters["legs"];
  }
  if (!target_) {
    command.reason = "no known free space to wander to";
    return command;  // stand still this cycle; the next scan may open space
  }
  if (auto path = field_.path_to(*grid_, *target_)) path_ = std::move(*path);
  command.path = path_;
  command.reason = "random waypoint";
  return command;
}

PlannerStats RandomWalkPolicy::stats() const {
  PlannerStats s = stats_;
  for (const auto& [name, n] : stop_.counters()) s.counters[name] += n;
  return s;
}

PlannerSnapshot RandomWalkPolicy::snapshot() const {
  PlannerSnapshot s;
  s.map = map_snapshot(*grid_);
  s.tour = path_;
  s.mode = mode_;
  add_stop_layers(stop_, s);
  return s;
}

std::unique_ptr<Policy> make_random_walk_policy(const PolicyContext& context) {
  auto reasoner = context.reasoner ? context.reasoner : reasoning::make_reasoner();
  return std::make_unique<RandomWalkPolicy>(read_random_walk_options(context.config, "random config"), context.seed,
                                            std::move(reasoner), context.sensor, context.budget);
}

}  // namespace ssr::planning
