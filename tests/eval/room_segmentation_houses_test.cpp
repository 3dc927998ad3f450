// SPDX-License-Identifier: Apache-2.0
// The room segmentation (mapping/room_segmentation.hpp) on generated houses mapped completely:
// most floor cells lie in a segment whose majority is their own room, more of them than in the
// planner's 4 m sub-regions; and what names a segment's room (docs/planner.md §12.9): every object
// in it, through the knowledge base's P(room | object), does; its floor area hardly does. The truth
// (room polygons, object categories) is read by the test only.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <algorithm>
#include <map>
#include <string>
#include <vector>

#include "ssr/mapping/room_segmentation.hpp"
#include "ssr/planning/ssr/room_beliefs.hpp"
#include "ssr/reasoning/knowledge_base.hpp"
#include "ssr/sim/house_generator.hpp"
#include "ssr/sim/scene_geometry.hpp"

namespace ssr {
namespace {

struct MappedHouse {
  mapping::OccupancyGrid grid;
  std::map<std::pair<int, int>, int> room_of_cell;  ///< free cells -> index of the room polygon
};

// Walls and objects whose bottom is below 1.2 m (the obstacle band) occupied, floor cells free.
MappedHouse map_completely(const sim::Scene& scene) {
  MappedHouse m;
  Box2 b{{1e9, 1e9}, {-1e9, -1e9}};
  for (const auto& r : scene.rooms)
    for (const auto& p : r.polygon) b.min = {std::min(b.min.x, p.x), std::min(b.min.y, p.y)}, b.max = {std::max(b.max.x, p.x), std::max(b.max.y, p.y)};
  const CellIndex lo = m.grid.to_index(b.min - Vec2{0.3, 0.3}), hi = m.grid.to_index(b.max + Vec2{0.3, 0.3});
  for (int y = lo.y; y <= hi.y; ++y)
    for (int x = lo.x; x <= hi.x; ++x) {
      const Vec2 c = m.grid.to_world({x, y});
      bool occupied = false;
      for (const auto& w : scene.walls) occupied = occupied || sim::distance_point_segment(c, w.a, w.b) < w.thickness / 2;
      for (const auto& o : scene.objects) {
        if (occupied || o.center.z - o.size.z / 2 > 1.2) continue;
        const Vec2 d = c - Vec2{o.center.x, o.center.y};
        const double u = std::cos(o.yaw) * d.x + std::sin(o.yaw) * d.y, v = -std::sin(o.yaw) * d.x + std::cos(o.yaw) * d.y;
        occupied = std::abs(u) <= o.size.x / 2 && std::abs(v) <= o.size.y / 2;
      }
      int room = -1;
      for (std::size_t i = 0; i < scene.rooms.size() && room < 0; ++i)
        if (sim::point_in_polygon(c, scene.rooms[i].polygon)) room = static_cast<int>(i);
      if (occupied) {
        m.grid.set_cell({x, y}, mapping::CellState::kOccupied);
      } else if (room >= 0) {
        m.grid.set_cell({x, y}, mapping::CellState::kFree);
        m.room_of_cell[{x, y}] = room;
      }
    }
  return m;
}

// The share of cells whose segment's majority room is their own, summed over houses.
struct Purity {
  long majority = 0, cells = 0;
  void add(const std::map<std::pair<int, int>, int>& room_of_cell, const std::function<long(int, int)>& segment_of) {
    std::map<long, std::map<int, long>> counts;
    for (const auto& [cell, room] : room_of_cell) {
      const long s = segment_of(cell.first, cell.second);
      if (s >= 0) ++counts[s][room];
    }
    for (const auto& [s, rooms] : counts) {
      long top = 0;
      for (const auto& [room, n] : rooms) top = std::max(top, n), cells += n;
      majority += top;
    }
  }
  double share() const { return cells > 0 ? static_cast<double>(majority) / static_cast<double>(cells) : 0.0; }
};

TEST(RoomSegmentationHouses, SegmentsHoldOneRoomMoreOftenThanTheSubregionGrid) {
  Purity segments, grid_4m;
  for (std::uint64_t seed = 1; seed <= 8; ++seed) {
    const MappedHouse m = map_completely(sim::generate_house(seed));
    mapping::RoomSegmentation rooms;
    rooms.compute(m.grid);
    segments.add(m.room_of_cell, [&](int x, int y) { return static_cast<long>(rooms.room_of({x, y})); });
    grid_4m.add(m.room_of_cell, [](int x, int y) {
      return static_cast<long>(std::floor(x / 40.0)) * 100000 + static_cast<long>(std::floor(y / 40.0)) + 50000;
    });
  }
  ASSERT_GT(segments.cells, 10000);
  EXPECT_GT(segments.share(), 0.8) << "grid " << grid_4m.share();
  EXPECT_GT(segments.share(), grid_4m.share() + 0.05);
}

// Of the segments whose majority room is a type the knowledge base knows, the share whose most
// likely type (uniform prior) is that room's, from the area alone and from every object inside.
TEST(RoomSegmentationHouses, ObjectsNameASegmentsRoomAndItsAreaHardlyDoes) {
  const auto kb = reasoning::KnowledgeBase::embedded();
  // A target no generated house holds, so that no object's label is left out of the evidence.
  const planning::ssr_planner::RoomModel model(kb, "fire_extinguisher");
  int segments = 0, by_area = 0, by_objects = 0;
  for (std::uint64_t seed = 1; seed <= 8; ++seed) {
    const sim::Scene scene = sim::generate_house(seed);
    const MappedHouse m = map_completely(scene);
    mapping::RoomSegmentation rooms;
    rooms.compute(m.grid);
    std::map<int, std::map<int, int>> votes;
    for (const auto& [cell, room] : m.room_of_cell)
      if (const int k = rooms.room_of({cell.first, cell.second}); k >= 0) ++votes[k][room];
    std::map<int, std::vector<std::string>> labels;
    for (const auto& object : scene.objects) {
      const int k = rooms.room_near(m.grid.to_index({object.center.x, object.center.y}), 5);
      if (k >= 0) labels[k].push_back(object.category);
    }
    for (const auto& [k, rooms_in_segment] : votes) {
      const auto majority = std::max_element(rooms_in_segment.begin(), rooms_in_segment.end(),
                                             [](const auto& a, const auto& b) { return a.second < b.second; });
      const auto type = model.room_index(scene.rooms[static_cast<std::size_t>(majority->first)].type);
      if (!type) continue;
      ++segments;
      auto top = [](const std::vector<double>& p) { return static_cast<std::size_t>(std::max_element(p.begin(), p.end()) - p.begin()); };
      by_area += top(model.area_likelihood(rooms.area(k), rooms.open(k))) == *type ? 1 : 0;
      by_objects += top(model.evidence(labels[k])) == *type ? 1 : 0;
    }
  }
  ASSERT_GT(segments, 50);
  const double area_share = static_cast<double>(by_area) / segments, object_share = static_cast<double>(by_objects) / segments;
  EXPECT_GT(object_share, 0.5) << "area " << area_share;
  EXPECT_LT(area_share, 0.2) << "objects " << object_share;
}

}  // namespace
}  // namespace ssr
