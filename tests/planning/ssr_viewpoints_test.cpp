// SPDX-License-Identifier: Apache-2.0
#include "ssr/planning/ssr/viewpoints.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <set>
#include <vector>

#include "ssr/core/random.hpp"
#include "ssr/mapping/grid_raytrace.hpp"

namespace ssr::planning::ssr_planner {
namespace {

using mapping::CellState;
using mapping::OccupancyGrid;

// 4 axis rays of 4 m from the centre (0.05, 0.05) of cell (0, 0): each reaches cell 40 (x = 4.05), so in an
// unseen free world they visit 1 shared + 4 × 40 = 161 cells: S_cov,max = 161.
ViewpointParams four_rays() {
  ViewpointParams p;
  p.rays = 4;
  p.sensor_range = 4.0;
  p.unknown_depth = 0.22;
  p.lambda1 = 1.0;
  p.lambda2 = 0.5;
  p.semantic_radius = 1.5;
  p.effective_relevance = 0.2;
  p.semantic_saturation = 2.0;
  p.min_coverage_cells = 3;
  p.screening_threshold = 0.01;
  p.min_marginal_score = 0.01;
  p.max_final = 5;
  return p;
}

// Free cells |x|, |y| <= 9 around cell (0, 0), unknown beyond, walls along x = -5 and y = -5.
OccupancyGrid corner_walls_grid() {
  OccupancyGrid grid;
  for (int y = -9; y <= 9; ++y)
    for (int x = -9; x <= 9; ++x) grid.set_cell({x, y}, CellState::kFree);
  for (int k = -9; k <= 9; ++k) {
    grid.set_cell({-5, k}, CellState::kOccupied);
    grid.set_cell({k, -5}, CellState::kOccupied);
  }
  return grid;
}

TEST(SsrViewpoints, MaxCoverageOfTheRays) {
  EXPECT_EQ(ViewpointEvaluator(four_rays(), 0.1).max_coverage(), 161);
}

TEST(SsrViewpoints, CoverageCountsUnknownCellsUntilWallsAndDepth) {
  // Free cells |x|, |y| <= 9 around the viewpoint cell (0, 0) (centre (0.05, 0.05)); unknown beyond.
  // Walls at x = -5 and y = -5 block the -x and -y rays. The +x ray meets unknown at cell 10
  // (0.95 m along) and counts cells 10, 11, 12 (0, 0.1, 0.2 m into unknown; 13 is 0.3 m > 0.22):
  // 3 cells; +y likewise: S_cov = 6.
  const OccupancyGrid grid = corner_walls_grid();
  // Semantic points: (1, 0) I = 0.5 counts; (0, 1.2) I = 0.1 is not effective; (2, 0) is beyond r = 1.5.
  const SemanticIndex cloud({{{1.0, 0.05}, 0.5, "sink"}, {{0.05, 1.2}, 0.1, "chair"}, {{2.0, 0.05}, 0.9, "towel"}});
  const ViewpointEvaluator eval(four_rays(), 0.1);
  const Viewpoint v = eval.evaluate(grid, nullptr, cloud, {0.05, 0.05});
  EXPECT_EQ(v.coverage, 6);
  EXPECT_EQ(v.semantic_count, 1);
  EXPECT_DOUBLE_EQ(v.coverage_term, 6.0 / 161.0);
  EXPECT_DOUBLE_EQ(v.semantic_term, 0.5);  // 1 / saturation 2
  // S_viewpoint = λ1·6/161 + λ2·0.5.
  EXPECT_NEAR(v.score, 6.0 / 161.0 + 0.25, 1e-12);
  const std::set<std::uint64_t> cells(v.unknown_cells.begin(), v.unknown_cells.end());
  EXPECT_TRUE(cells.count(pack_cell({10, 0})));
  EXPECT_TRUE(cells.count(pack_cell({12, 0})));
  EXPECT_FALSE(cells.count(pack_cell({13, 0})));
  EXPECT_TRUE(cells.count(pack_cell({0, 11})));
}

TEST(SsrViewpoints, ANarrowCameraCountsOneHeadingsSector) {
  // A 90 deg camera: of the 4 axis rays only the one it faces counts. S_cov,max = 1 + 40 = 41 (the
  // ray at heading 0 in the unseen free world); from the corner viewpoint the +x and +y rays each
  // count 3 cells, so the best heading sees 3 (heading 0 wins the tie: the first of the 12).
  ViewpointParams p = four_rays();
  p.fov_deg = 90.0;
  const ViewpointEvaluator eval(p, 0.1);
  EXPECT_EQ(eval.max_coverage(), 41);
  const Viewpoint v = eval.evaluate(corner_walls_grid(), nullptr, SemanticIndex(), {0.05, 0.05});
  EXPECT_EQ(v.coverage, 3);
  EXPECT_DOUBLE_EQ(v.heading, 0.0);
  EXPECT_DOUBLE_EQ(v.coverage_term, 3.0 / 41.0);
  const std::set<std::uint64_t> cells(v.unknown_cells.begin(), v.unknown_cells.end());
  EXPECT_TRUE(cells.count(pack_cell({10, 0})));
  EXPECT_FALSE(cells.count(pack_cell({0, 10})));
  // A wall on the +x side as well: only the +y ray counts; the first heading whose +-45 deg sector
  // holds it is 60 deg (the 3rd of 12, counted from +x).
  OccupancyGrid grid = corner_walls_grid();
  for (int k = -9; k <= 9; ++k) grid.set_cell({5, k}, CellState::kOccupied);
  const Viewpoint turned = eval.evaluate(grid, nullptr, SemanticIndex(), {0.05, 0.05});
  EXPECT_EQ(turned.coverage, 3);
  EXPECT_NEAR(turned.heading, M_PI / 3, 1e-12);
  EXPECT_TRUE(std::set<std::uint64_t>(turned.unknown_cells.begin(), turned.unknown_cells.end()).count(pack_cell({0, 10})));
  // All around, both rays count.
  EXPECT_EQ(ViewpointEvaluator(four_rays(), 0.1).evaluate(corner_walls_grid(), nullptr, SemanticIndex(), {0.05, 0.05}).coverage, 6);
}

TEST(SsrViewpoints, ScoreFormulaAndSaturation) {
  const ViewpointEvaluator eval(four_rays(), 0.1);
  EXPECT_DOUBLE_EQ(eval.score(161, 0), 1.0);
  EXPECT_DOUBLE_EQ(eval.score(322, 0), 1.0);  // the coverage term saturates at 1 too
  EXPECT_DOUBLE_EQ(eval.score(322, 1), 1.25);
  EXPECT_DOUBLE_EQ(eval.score(0, 1), 0.25);
  EXPECT_DOUBLE_EQ(eval.score(0, 10), 0.5);  // semantic term saturates at 1
}

Viewpoint synthetic(double x, std::vector<std::uint64_t> cells, std::vector<std::uint32_t> sem, const ViewpointEvaluator& e) {
  Viewpoint v;
  v.position = {x, 0};
  v.unknown_cells = std::move(cells);
  v.semantic_ids = std::move(sem);
  v.coverage = static_cast<int>(v.unknown_cells.size());
  v.semantic_count = static_cast<int>(v.semantic_ids.size());
  v.score = e.score(v.coverage, v.semantic_count);
  return v;
}

std::vector<std::uint64_t> range(std::uint64_t a, std::uint64_t b) {
  std::vector<std::uint64_t> out;
  for (auto i = a; i <= b; ++i) out.push_back(i);
  return out;
}

TEST(SsrViewpoints, GreedyScreeningDropsViewpointsThatSeeTheSameCells) {
  const ViewpointEvaluator e(four_rays(), 0.1);
  ViewpointSet set;
  set.sampled.push_back(synthetic(0, range(1, 10), {}, e));   // A: 10 cells, score 10/161
  set.sampled.push_back(synthetic(1, range(1, 9), {}, e));    // B: 9 cells, all seen by A
  set.sampled.push_back(synthetic(2, range(20, 25), {}, e));  // C: 6 new cells
  set.sampled.push_back(synthetic(3, range(30, 31), {0}, e)); // D: 2 cells < min_coverage_cells
  set.sampled.push_back(synthetic(4, {}, {}, e));             // E: nothing
  e.screen(set);
  EXPECT_EQ(set.screened, (std::vector<std::size_t>{0, 1, 2}));
  EXPECT_EQ(set.weighted, (std::vector<std::size_t>{3}));
  // A first; B's marginal gain is 0 cells; C adds 6: final = A, C.
  EXPECT_EQ(set.final, (std::vector<std::size_t>{0, 2}));
}

TEST(SsrViewpoints, SemanticPointsCountOnceInTheMarginalScore) {
  auto p = four_rays();
  p.lambda1 = 0.1;
  p.lambda2 = 1.0;
  p.semantic_saturation = 1.0;
  const ViewpointEvaluator e(p, 0.1);
  ViewpointSet set;
  set.sampled.push_back(synthetic(0, range(1, 4), {7}, e));     // 0.1·4/161 + 1
  set.sampled.push_back(synthetic(1, range(11, 14), {7}, e));   // same point: marginal 0.1·4/161 < 0.01
  set.sampled.push_back(synthetic(2, range(21, 24), {8}, e));   // a new point
  e.screen(set);
  EXPECT_EQ(set.final, (std::vector<std::size_t>{0, 2}));
}

// viewpoint_lookahead with four_rays (λ1 1, λ2 0.5, S_cov,max 161) and a room match of 1 on the
// cells of keys <= 6 (x 0, y <= 6) and 0.25 beyond: S = c·(1 + 0.5·m̄), and the marginal score of a
// later pick keeps its m̄.
TEST(SsrViewpoints, LookaheadScoresWhatAViewpointRevealsByItsRoomMatch) {
  const ViewpointEvaluator e(four_rays(), 0.1);
  auto match = [](const CellIndex& c) { return c.y <= 6 ? 1.0 : 0.25; };
  auto looking = [&](double x, std::vector<std::uint64_t> cells, std::vector<std::uint32_t> sem) {
    Viewpoint v = synthetic(x, std::move(cells), std::move(sem), e);
    v.coverage_term = e.coverage_term(v.coverage);
    apply_lookahead(v, e, match);
    return v;
  };
  ViewpointSet set;
  set.sampled.push_back(looking(0, range(1, 10), {3}));  // A: m̄ = (6 + 4·0.25) / 10 = 0.7
  set.sampled.push_back(looking(1, range(3, 14), {}));   // D: m̄ = (4 + 8·0.25) / 12 = 0.5
  set.sampled.push_back(looking(2, range(20, 25), {}));  // C: m̄ = 0.25
  const Viewpoint& a = set.sampled[0];
  EXPECT_DOUBLE_EQ(a.cell_match, 0.7);
  EXPECT_DOUBLE_EQ(a.semantic_term, 10.0 / 161 * 0.7);
  EXPECT_NEAR(a.score, 10.0 / 161 * 1.35, 1e-15);
  EXPECT_EQ(a.semantic_count, 0);  // the point beside it no longer counts
  EXPECT_NEAR(set.sampled[1].score, 12.0 / 161 * 1.25, 1e-15);  // 0.0932 > A's 0.0839
  EXPECT_NEAR(set.sampled[2].score, 6.0 / 161 * 1.125, 1e-15);
  e.screen(set);
  // D first; A then reveals 2 new cells (< min_coverage_cells); C's 6 cells are all new: D, C.
  EXPECT_EQ(set.final, (std::vector<std::size_t>{1, 2}));
  // Without the look-ahead A's 10 cells and its semantic point outscore D's 12 cells.
  EXPECT_GT(e.score(10, 1), e.score(12, 0));
}

TEST(SsrViewpoints, MaxFinalCapsThePicks) {
  auto p = four_rays();
  p.max_final = 2;
  const ViewpointEvaluator e(p, 0.1);
  ViewpointSet set;
  for (int i = 0; i < 5; ++i) set.sampled.push_back(synthetic(i, range(10 * i + 1, 10 * i + 5), {}, e));
  e.screen(set);
  EXPECT_EQ(set.final.size(), 2u);
}

TEST(SsrViewpoints, SamplesAreDistinctTraversableCellsInTheArea) {
  OccupancyGrid grid;
  for (int y = -30; y <= 30; ++y)
    for (int x = -30; x <= 30; ++x) grid.set_cell({x, y}, CellState::kFree);
  grid.set_cell({0, 0}, CellState::kOccupied);
  Rng rng(42);
  const Box2 area{{-1.0, -1.0}, {1.0, 1.0}};
  const auto pts = sample_traversable(grid, area, 100, rng);
  ASSERT_EQ(pts.size(), 100u);
  std::set<std::pair<int, int>> seen;
  for (const auto& p : pts) {
    const CellIndex c = grid.to_index(p);
    EXPECT_TRUE(grid.is_traversable(c));
    EXPECT_TRUE(area.contains(p));
    EXPECT_TRUE(seen.insert({c.x, c.y}).second) << "duplicate sample";
  }
  // Deterministic per seed.
  Rng a(7), b(7);
  EXPECT_EQ(sample_traversable(grid, area, 10, a), sample_traversable(grid, area, 10, b));
  // Asking for more than exist returns them all.
  Rng c(1);
  const Box2 tiny{{2.0, 2.0}, {2.19, 2.19}};
  EXPECT_EQ(sample_traversable(grid, tiny, 50, c).size(), 4u);
}

TEST(SsrCameraCoverage, MarksFreeCellsAndTheFirstWallInTheFov) {
  // Free cells x in [0, 9] along the row y = 0, a wall at x = 10, free beyond it.
  OccupancyGrid grid;
  for (int x = -3; x <= 20; ++x) grid.set_cell({x, 0}, CellState::kFree);
  grid.set_cell({10, 0}, CellState::kOccupied);
  CameraCoverage cam(4.0, 1.0, 1);  // a single ray along the yaw
  EXPECT_EQ(cam.update(grid, {0.05, 0.05, 0.0}), 11);  // cells 0..9 and the wall cell 10
  EXPECT_TRUE(cam.covered({0, 0}));
  EXPECT_TRUE(cam.covered({10, 0}));
  EXPECT_FALSE(cam.covered({11, 0}));  // behind the wall
  EXPECT_FALSE(cam.covered({-1, 0}));  // behind the camera
  EXPECT_EQ(cam.update(grid, {0.05, 0.05, 0.0}), 0);  // nothing new
  EXPECT_EQ(cam.covered_count(), 11u);
}

TEST(SsrCameraCoverage, CoveredCellsAreNoLongerUnobserved) {
  // A corridor row y = 0 free from x = -3 to 20, walls above and below; a 4-ray viewpoint at cell 0.
  OccupancyGrid grid;
  for (int x = -3; x <= 20; ++x) {
    grid.set_cell({x, 0}, CellState::kFree);
    grid.set_cell({x, 1}, CellState::kOccupied);
    grid.set_cell({x, -1}, CellState::kOccupied);
  }
  grid.set_cell({-4, 0}, CellState::kOccupied);
  const SemanticIndex cloud;
  const ViewpointEvaluator eval(four_rays(), 0.1);
  CameraCoverage cam(4.0, 1.0, 1);
  // Unseen: +x ray cells 0..20 (21, then unknown 21, 22, 23 up to 0.22 m deep: 3 more), -x ray cells
  // -1..-3 free and the wall -4 (4), up and down rays the walls (1 each): 21 + 3 + 4 + 2 = 30.
  EXPECT_EQ(eval.evaluate(grid, &cam, cloud, {0.05, 0.05}).coverage, 30);
  // Without a camera layer only unknown cells count: 3.
  EXPECT_EQ(eval.evaluate(grid, nullptr, cloud, {0.05, 0.05}).coverage, 3);
  // The camera looks along +x from cell 0: cells 0..20 covered (ray stops at unknown 21).
  cam.update(grid, {0.05, 0.05, 0.0});
  EXPECT_EQ(eval.evaluate(grid, &cam, cloud, {0.05, 0.05}).coverage, 30 - 21);
}

TEST(SsrViewpoints, CameraCoverageModesChooseWhichKnownCellsCount) {
  // The grid of CoverageCountsUnknownCellsUntilWallsAndDepth, with a camera layer that has seen
  // nothing. All-unknown normaliser of the 4 rays (0.22 m deep from the cell centre): cells 0, ±1,
  // ±2 on both axes = 9.
  const OccupancyGrid grid = corner_walls_grid();
  const SemanticIndex cloud;
  const CameraCoverage cam(4.0, 1.0, 1);
  ViewpointParams p = four_rays();
  p.camera_mode = CameraCoverageMode::kSurfaces;
  const ViewpointEvaluator surfaces(p, 0.1);
  EXPECT_EQ(surfaces.max_coverage(), 9);
  // 6 unknown cells (+x, +y) and the two wall cells (-5, 0), (0, -5) the camera has not seen.
  const Viewpoint vs = surfaces.evaluate(grid, &cam, cloud, {0.05, 0.05});
  EXPECT_EQ(vs.coverage, 8);
  EXPECT_DOUBLE_EQ(vs.coverage_term, 8.0 / 9.0);
  p.camera_mode = CameraCoverageMode::kOff;
  const ViewpointEvaluator off(p, 0.1);
  EXPECT_EQ(off.max_coverage(), 9);
  EXPECT_EQ(off.evaluate(grid, &cam, cloud, {0.05, 0.05}).coverage, 6);  // unknown cells only
  // kCells also counts the 4 × 4 free cells before the walls and the 4 × 9 free cells before the unknown.
  p.camera_mode = CameraCoverageMode::kCells;
  EXPECT_EQ(ViewpointEvaluator(p, 0.1).evaluate(grid, &cam, cloud, {0.05, 0.05}).coverage, 6 + 2 + 1 + 2 * 4 + 2 * 9);
}

// S_cov's cells as the rule reads (viewpoints.hpp): every ray stepped with SegmentWalk from v,
// unknown cells up to unknown_depth into unknown space, known cells the camera has not covered as
// the mode says, a ray stopping after an occupied cell. Sorted, distinct. With `heading`, only the
// rays within fov_deg / 2 of it.
std::vector<std::uint64_t> stepped_coverage(const OccupancyGrid& grid, const CameraCoverage* camera,
                                            const ViewpointParams& p, const Vec2& v,
                                            std::optional<double> heading = std::nullopt) {
  std::set<std::uint64_t> cells;
  for (int k = 0; k < p.rays; ++k) {
    const double a = 2.0 * M_PI * k / p.rays;
    if (heading && std::abs(wrap_angle(a - *heading)) > 0.5 * p.fov_deg * M_PI / 180.0 + 1e-12) continue;
    double unknown_start = -1.0;
    for (mapping::SegmentWalk w(v, v + Vec2{std::cos(a), std::sin(a)} * p.sensor_range, grid.resolution());;) {
      const CellIndex c{w.x, w.y};
      const CellState s = grid.state(c);
      if (s == CellState::kUnknown) {
        const double along = w.t_enter * p.sensor_range;
        if (unknown_start < 0) unknown_start = along;
        if (along - unknown_start > p.unknown_depth) break;
        cells.insert(pack_cell(c));
      } else {
        const bool mode_counts = p.camera_mode == CameraCoverageMode::kCells ||
                                 (p.camera_mode == CameraCoverageMode::kSurfaces && s == CellState::kOccupied);
        const bool covered = camera == nullptr || camera->covered(c);
        if (mode_counts && !covered) cells.insert(pack_cell(c));
        if (s == CellState::kOccupied) break;
      }
      if (!w.advance()) break;
    }
  }
  return {cells.begin(), cells.end()};
}

TEST(SsrViewpoints, CellCentresCountWhatSteppingEveryRayCounts) {
  // Random rooms of unknown, free and occupied cells with a camera layer that has seen part of them;
  // viewpoints on cell centres all over the grid (rays inside it, crossing its edges, far from the
  // origin), 120 rays of 4 m as configured: the precomputed walks must count exactly what stepping
  // every ray counts, in every camera mode.
  Rng rng(17);
  int compared = 0;
  for (int trial = 0; trial < 6; ++trial) {
    OccupancyGrid grid;
    const CellIndex origin{trial % 2 == 0 ? 0 : 700000, trial % 3 == 0 ? 0 : -900000};
    for (int y = -60; y <= 60; ++y) {
      for (int x = -60; x <= 60; ++x) {
        const double u = rng.uniform();
        if (u < 0.75) grid.set_cell({origin.x + x, origin.y + y}, u < 0.68 ? CellState::kFree : CellState::kOccupied);
      }
    }
    CameraCoverage camera(4.0, 1.5, 60);
    for (int i = 0; i < 8; ++i) {
      camera.update(grid, Pose2{grid.to_world({origin.x + rng.range(-50, 50), origin.y + rng.range(-50, 50)}).x,
                                grid.to_world({origin.x, origin.y + rng.range(-50, 50)}).y, rng.uniform(-3.0, 3.0)});
    }
    for (const auto mode : {CameraCoverageMode::kOff, CameraCoverageMode::kSurfaces, CameraCoverageMode::kCells}) {
      ViewpointParams p;
      p.camera_mode = mode;
      p.unknown_depth = 0.5 + 0.25 * trial;  // 1.0 (the configured depth) in trial 2: the axis ties
      const ViewpointEvaluator evaluator(p, grid.resolution());
      const SemanticIndex cloud;
      for (int i = 0; i < 25; ++i) {
        const Vec2 v = grid.to_world({origin.x + rng.range(-70, 70), origin.y + rng.range(-70, 70)});
        auto counted = evaluator.evaluate(grid, &camera, cloud, v).unknown_cells;
        std::sort(counted.begin(), counted.end());
        ASSERT_EQ(counted, stepped_coverage(grid, &camera, p, v)) << "trial " << trial << " viewpoint " << i;
        ++compared;
      }
    }
  }
  EXPECT_EQ(compared, 6 * 3 * 25);
}

TEST(SsrViewpoints, ANarrowCameraListsTheBestSectorsCellsInKeyOrder) {
  // The best sector's cells are put in order by counting passes over the window around the
  // viewpoint, not by std::sort: still ascending pack_cell keys (negative coordinates, large
  // unsigned values, after the others) where the window spans 0 on either axis or lies far from it.
  Rng rng(23);
  int compared = 0;
  for (const CellIndex origin : {CellIndex{0, 0}, CellIndex{700000, -900000}, CellIndex{-3, 40}}) {
    OccupancyGrid grid;
    for (int y = -60; y <= 60; ++y) {
      for (int x = -60; x <= 60; ++x) {
        const double u = rng.uniform();
        if (u < 0.75) grid.set_cell({origin.x + x, origin.y + y}, u < 0.68 ? CellState::kFree : CellState::kOccupied);
      }
    }
    ViewpointParams p;
    p.fov_deg = 79.0;
    p.camera_mode = CameraCoverageMode::kOff;
    const ViewpointEvaluator evaluator(p, grid.resolution());
    for (int i = 0; i < 40; ++i) {
      Vec2 v = grid.to_world({origin.x + rng.range(-50, 50), origin.y + rng.range(-50, 50)});
      if (i % 4 == 3) v += Vec2{0.013, -0.027};  // off a cell centre: rays stepped, not precomputed
      const Viewpoint vp = evaluator.evaluate(grid, nullptr, SemanticIndex(), v);
      ASSERT_EQ(vp.unknown_cells, stepped_coverage(grid, nullptr, p, v, vp.heading)) << "viewpoint " << i;
      ++compared;
    }
  }
  EXPECT_EQ(compared, 3 * 40);
}

}  // namespace
}  // namespace ssr::planning::ssr_planner
