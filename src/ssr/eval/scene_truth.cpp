// SPDX-License-Identifier: Apache-2.0
#include "ssr/eval/scene_truth.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "ssr/core/error.hpp"
#include "ssr/sim/mesh_scene.hpp"

namespace ssr::eval {

bool TruthOptions::is_valid(std::string* error) const {
  return nav.is_valid(error) && view.is_valid(error);
}

SceneTruth::SceneTruth(sim::Scene scene, TruthOptions options) : scene_(std::move(scene)), options_(options) {
  std::string error;
  if (!options_.is_valid(&error)) throw Error("scene ground truth options: " + error);
  grid_ = std::make_unique<sim::NavGrid>(scene_, options_.nav);
  caster_ = std::make_unique<sim::RayCaster>(scene_);
  std::size_t best = 0;
  for (int label = 0; label < grid_->component_count(); ++label) {
    if (grid_->component_size(label) > best) {
      best = grid_->component_size(label);
      main_component_ = label;
    }
  }
  if (main_component_ == sim::NavGrid::kNoComponent) throw Error("scene '" + scene_.name + "' has no navigable floor");
}

const SceneTruth::Goal& SceneTruth::cached_goal(const std::string& key,
                                                const std::function<std::vector<CellIndex>()>& view_cells) const {
  {
    std::lock_guard lock(mutex_);
    if (auto it = goals_.find(key); it != goals_.end()) return *it->second;
  }
  // Built outside the lock (ray casts and a Dijkstra, tens of ms); a racing duplicate is identical
  // and simply dropped.
  auto goal = std::make_shared<Goal>();
  goal->cells = view_cells();
  goal->field = std::make_shared<const sim::GeodesicField>(*grid_, goal->cells);
  std::lock_guard lock(mutex_);
  return *goals_.emplace(key, std::move(goal)).first->second;
}

const SceneTruth::Goal& SceneTruth::goal(const std::string& category) const {
  return cached_goal(category,
                     [&] { return sim::category_view_cells(*grid_, *caster_, scene_, category, options_.view); });
}

std::shared_ptr<const sim::GeodesicField> SceneTruth::goal_field(const std::string& category) const {
  return goal(category).field;
}

const std::vector<CellIndex>& SceneTruth::goal_view_cells(const std::string& category) const {
  return goal(category).cells;
}

std::vector<CellIndex> SceneTruth::cells_near_view_points(const std::vector<Vec2>& view_points) const {
  std::vector<CellIndex> cells;
  const double res = grid_->resolution();
  const int reach = static_cast<int>(std::ceil(kViewPointSuccessDistance / res)) + 1;
  for (const Vec2& p : view_points) {
    const CellIndex c = grid_->to_index(p);
    bool any = false;
    for (int dy = -reach; dy <= reach; ++dy) {
      for (int dx = -reach; dx <= reach; ++dx) {
        const CellIndex n{c.x + dx, c.y + dy};
        if (grid_->navigable(n) && distance(grid_->to_world(n), p) <= kViewPointSuccessDistance) {
          cells.push_back(n);
          any = true;
        }
      }
    }
    // A view point just off our grid (navmesh and grid differ by a cell) still counts.
    if (!any) {
      if (const auto snapped = grid_->nearest_navigable(p, sim::kDefaultSnapRadius)) cells.push_back(*snapped);
    }
  }
  std::sort(cells.begin(), cells.end(), [](const CellIndex& a, const CellIndex& b) {
    return a.y != b.y ? a.y < b.y : a.x < b.x;
  });
  cells.erase(std::unique(cells.begin(), cells.end()), cells.end());
  return cells;
}

const SceneTruth::Goal& SceneTruth::view_point_goal(const std::vector<Vec2>& view_points) const {
  // Keyed by the points themselves: the episodes of one goal object share them.
  std::string key = "#view_points";
  for (const Vec2& p : view_points) {
    char text[64];
    std::snprintf(text, sizeof text, " %.4f,%.4f", p.x, p.y);
    key.append(text);
  }
  return cached_goal(key, [&] { return cells_near_view_points(view_points); });
}

std::shared_ptr<const sim::GeodesicField> SceneTruth::view_point_field(const std::vector<Vec2>& view_points) const {
  return view_point_goal(view_points).field;
}

const std::vector<CellIndex>& SceneTruth::view_point_cells(const std::vector<Vec2>& view_points) const {
  return view_point_goal(view_points).cells;
}

std::shared_ptr<const sim::GeodesicField> episode_goal_field(const SceneTruth& truth, const Episode& episode) {
  return episode.goal_view_points.empty() ? truth.goal_field(episode.goal_category)
                                          : truth.view_point_field(episode.goal_view_points);
}

const std::vector<CellIndex>& episode_goal_view_cells(const SceneTruth& truth, const Episode& episode) {
  return episode.goal_view_points.empty() ? truth.goal_view_cells(episode.goal_category)
                                          : truth.view_point_cells(episode.goal_view_points);
}

int SceneTruth::instance_count(const std::string& category) const {
  int n = 0;
  for (const auto& o : scene_.objects) n += o.category == category ? 1 : 0;
  return n;
}

std::shared_ptr<const SceneTruth> SceneCache::get(const std::filesystem::path& path, std::optional<double> floor_z) {
  std::string key = std::filesystem::weakly_canonical(path).string();
  const bool mesh = sim::is_mesh_scene_file(path);
  if (mesh && floor_z) key.append("@").append(std::to_string(*floor_z));
  std::lock_guard lock(mutex_);
  if (auto it = scenes_.find(key); it != scenes_.end()) {
    it->second.last_use = ++uses_;
    return it->second.truth;
  }
  auto truth = std::make_shared<const SceneTruth>(
      mesh ? sim::load_mesh_scene(path, sim::MeshSceneOptions{floor_z}) : sim::load_scene(path), options_);
  if (scenes_.size() >= capacity_) {
    auto oldest = scenes_.begin();
    for (auto it = scenes_.begin(); it != scenes_.end(); ++it) {
      if (it->second.last_use < oldest->second.last_use) oldest = it;
    }
    scenes_.erase(oldest);
  }
  scenes_.emplace(key, Entry{truth, ++uses_});
  return truth;
}

}  // namespace ssr::eval
