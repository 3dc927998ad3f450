// SPDX-License-Identifier: Apache-2.0
// S_cov of one replan: ViewpointEvaluator::evaluate over the 120 viewpoint samples `ssr` draws per
// cycle, on a half-explored 30 x 30 m house of 5 m rooms (the known part a disc of 9 m around the
// robot, the rest unknown), for the robot preset's all-around sensor and the habitat preset's 79 deg
// camera (best of 12 headings). Run: build/<dir>/bench/viewpoint_bench
#include <benchmark/benchmark.h>

#include <vector>

#include "ssr/core/random.hpp"
#include "ssr/mapping/occupancy_grid.hpp"
#include "ssr/planning/ssr/semantic_index.hpp"
#include "ssr/planning/ssr/viewpoints.hpp"

namespace {

using namespace ssr;
using mapping::CellState;
using planning::ssr_planner::SemanticIndex;
using planning::ssr_planner::ViewpointEvaluator;
using planning::ssr_planner::ViewpointParams;

constexpr int kSamples = 120;
const Vec2 kRobot{8.0, 15.0};

// Walls every 5 m with 1 m doors; only cells within 9 m of the robot are known.
mapping::OccupancyGrid half_explored_house() {
  mapping::OccupancyGrid grid;
  grid.mark_free_disc(kRobot, 9.0);
  for (int i = 0; i <= 300; ++i) {
    for (int k = 0; k <= 6; ++k) {
      const int wall = k * 50;
      const bool door = (i % 50) >= 20 && (i % 50) < 30 && k != 0 && k != 6;
      if (door) continue;
      for (const CellIndex c : {CellIndex{wall, i}, CellIndex{i, wall}}) {
        if ((grid.to_world(c) - kRobot).squared_norm() <= 81.0) grid.set_cell(c, CellState::kOccupied);
      }
    }
  }
  return grid;
}

void evaluate_samples(benchmark::State& state, double fov_deg) {
  const auto grid = half_explored_house();
  ViewpointParams params;
  params.camera_mode = planning::ssr_planner::CameraCoverageMode::kOff;
  params.fov_deg = fov_deg;
  const ViewpointEvaluator evaluator(params, grid.resolution());
  const SemanticIndex cloud;
  Rng rng(3);
  const auto samples = planning::ssr_planner::sample_traversable(
      grid, Box2{kRobot - Vec2{8.0, 8.0}, kRobot + Vec2{8.0, 8.0}}, kSamples, rng);
  long cells = 0;
  for (auto _ : state) {
    for (const Vec2& v : samples) {
      const auto vp = evaluator.evaluate(grid, nullptr, cloud, v);
      cells += vp.coverage;
      benchmark::DoNotOptimize(vp);
    }
  }
  state.counters["cells_per_sample"] =
      static_cast<double>(cells) / static_cast<double>(state.iterations() * static_cast<long>(samples.size()));
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(samples.size()));
}

void BM_ViewpointsAllAround(benchmark::State& state) { evaluate_samples(state, 360.0); }
void BM_ViewpointsCamera79(benchmark::State& state) { evaluate_samples(state, 79.0); }

BENCHMARK(BM_ViewpointsAllAround)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ViewpointsCamera79)->Unit(benchmark::kMillisecond);

}  // namespace
