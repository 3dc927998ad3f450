// SPDX-License-Identifier: Apache-2.0
#pragma once
// Everything the evaluator knows about one scene that the planner must not: the scene itself,
// the ground-truth navigable grid, the ray caster for the sensors, and the geodesic field to the
// goal view cells of each category (built on first use). Immutable after construction apart from
// that lazy cache, which is thread-safe, so one SceneTruth serves many episodes at once.
#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "ssr/eval/episode.hpp"
#include "ssr/sim/geodesic.hpp"
#include "ssr/sim/nav_grid.hpp"
#include "ssr/sim/ray_caster.hpp"
#include "ssr/sim/scene.hpp"
#include "ssr/sim/view_points.hpp"

namespace ssr::eval {

struct TruthOptions {
  sim::NavGridOptions nav;
  /// Goal view cells: navigable cells within view.view_distance (Habitat's success_distance) of a
  /// goal instance's footprint from which it is visible at the camera's height (view_points.hpp).
  /// Stopping on one is a success.
  sim::ViewPointOptions view;
  bool is_valid(std::string* error) const;
};

/// Habitat ObjectNav success_distance to a goal's view points (m).
inline constexpr double kViewPointSuccessDistance = 0.1;

class SceneTruth {
 public:
  /// Throws ssr::Error on invalid options or a scene without floor.
  SceneTruth(sim::Scene scene, TruthOptions options = {});
  SceneTruth(const SceneTruth&) = delete;
  SceneTruth& operator=(const SceneTruth&) = delete;

  const sim::Scene& scene() const { return scene_; }
  const sim::NavGrid& grid() const { return *grid_; }
  const sim::RayCaster& caster() const { return *caster_; }
  const TruthOptions& options() const { return options_; }
  /// Label of the largest connected navigable component (ties: lowest label); starts live here.
  int main_component() const { return main_component_; }

  /// Geodesic field to the goal view cells of `category` (no sources if the category is absent).
  std::shared_ptr<const sim::GeodesicField> goal_field(const std::string& category) const;
  /// The goal view cells of `category` (row-major; empty if absent), cached like goal_field.
  const std::vector<CellIndex>& goal_view_cells(const std::string& category) const;
  /// Goal view cells given explicitly (a Habitat dataset's `view_points`, the episode's
  /// goal_view_points): the navigable cells within kViewPointSuccessDistance of any view point (or
  /// the nearest one within the snap radius). They replace the visibility rule for such episodes.
  const std::vector<CellIndex>& view_point_cells(const std::vector<Vec2>& view_points) const;
  /// Geodesic field to view_point_cells(view_points), cached like goal_field.
  std::shared_ptr<const sim::GeodesicField> view_point_field(const std::vector<Vec2>& view_points) const;
  /// Number of instances of `category` in the scene.
  int instance_count(const std::string& category) const;

 private:
  sim::Scene scene_;
  TruthOptions options_;
  std::unique_ptr<sim::NavGrid> grid_;
  std::unique_ptr<sim::RayCaster> caster_;
  int main_component_ = sim::NavGrid::kNoComponent;
  mutable std::mutex mutex_;
  struct Goal {
    std::vector<CellIndex> cells;
    std::shared_ptr<const sim::GeodesicField> field;
  };
  const Goal& goal(const std::string& category) const;
  const Goal& view_point_goal(const std::vector<Vec2>& view_points) const;
  std::vector<CellIndex> cells_near_view_points(const std::vector<Vec2>& view_points) const;
  const Goal& cached_goal(const std::string& key, const std::function<std::vector<CellIndex>()>& view_cells) const;
  /// Keyed by category, or by "#view_points x,y ..." for explicit view points.
  mutable std::map<std::string, std::shared_ptr<const Goal>> goals_;
};

/// The goal view cells an episode is scored against (stopping on one is a success): an episode
/// that carries goal_view_points (Habitat datasets) uses them (view_point_cells); our own episodes
/// use the visibility rule of the goal category (goal_view_cells).
const std::vector<CellIndex>& episode_goal_view_cells(const SceneTruth& truth, const Episode& episode);
/// Geodesic field to episode_goal_view_cells.
std::shared_ptr<const sim::GeodesicField> episode_goal_field(const SceneTruth& truth, const Episode& episode);

/// Loads scenes by path and shares them (thread-safe). Used by eval across episodes. Keeps the
/// `capacity` most recently used scenes: an eval over many houses held every one it had loaded
/// (about 4.5 MB per generated house: 430 MB after 2000 episodes over 100 houses, the soak test in
/// docs/hardening.md). A scene still in use by an episode stays alive through its shared_ptr.
class SceneCache {
 public:
  static constexpr std::size_t kDefaultCapacity = 8;
  explicit SceneCache(TruthOptions options = {}, std::size_t capacity = kDefaultCapacity)
      : options_(options), capacity_(capacity < 1 ? 1 : capacity) {}
  /// `floor_z` (scanned scenes only): the floor to slice at, file frame; none = the largest.
  std::shared_ptr<const SceneTruth> get(const std::filesystem::path& path,
                                        std::optional<double> floor_z = std::nullopt);

 private:
  struct Entry {
    std::shared_ptr<const SceneTruth> truth;
    std::uint64_t last_use = 0;
  };
  TruthOptions options_;
  std::size_t capacity_;
  std::mutex mutex_;
  std::uint64_t uses_ = 0;
  std::map<std::string, Entry> scenes_;
};

}  // namespace ssr::eval
