// SPDX-License-Identifier: Apache-2.0
// Planning time per cycle of `ssr`, `ssr_geometric` and `tare` on a recorded simulator episode in a large generated
// house (the planner issue's benchmark). Recording: the simulator (Embree lidar and depth camera,
// noisy detector) runs `ssr` closed-loop and keeps every Observation. Measurement: a fresh planner
// is fed the first half of the recording untimed (so its map, semantic cloud, regions and coverage
// memory are those of a real mid-episode state), then every cycle of the second half is timed.
// Every cycle replans (replan_period_s is set tiny). Counters: wall and thread-CPU mean / p95 /
// max per cycle, and the mean wall time per stage (PlannerStats deltas over the timed half).
#include <benchmark/benchmark.h>

#include <chrono>
#include <cstdio>
#include <memory>
#include <vector>

#include "bench_timing.hpp"
#include "ssr/core/config.hpp"
#include "ssr/eval/episode_generator.hpp"
#include "ssr/eval/runner.hpp"
#include "ssr/sim/house_generator.hpp"

namespace {

using namespace ssr;

constexpr std::uint64_t kHouseSeed = 4242;
constexpr int kMinCycles = 200;

class Recorder : public eval::StepObserver {
 public:
  void on_step(int, const Observation& observation, const planning::Policy&) override { obs.push_back(observation); }
  void on_end(int, const planning::Policy&) override {}
  std::vector<Observation> obs;
};

struct Recording {
  std::vector<Observation> obs;
  Goal goal;
  std::string house;
};

// The first episode of the house whose ssr run lasts at least kMinCycles cycles (a short run has
// no "mid-episode" worth measuring).
Recording record(const std::shared_ptr<reasoning::Reasoner>& reasoner) {
  sim::HouseGeneratorOptions large;
  large.size = sim::HouseSize::large;
  auto truth = std::make_shared<const eval::SceneTruth>(sim::generate_house(kHouseSeed, large));
  eval::EpisodeGenOptions gen;
  gen.per_scene = 12;
  gen.seed = kHouseSeed;
  const auto episodes = eval::generate_episodes({{truth, "house.json", "large"}}, gen).episodes;
  Recording best;
  for (const auto& e : episodes) {
    Recorder recorder;
    eval::run_episode(*truth, e, {"ssr", YAML::Node(), reasoner, "ssr"}, eval::RunOptions{}, &recorder);
    if (recorder.obs.size() > best.obs.size()) {
      best.obs = std::move(recorder.obs);
      best.goal = {e.goal_category, e.instruction};
      best.house = e.id;
    }
    if (static_cast<int>(best.obs.size()) >= kMinCycles) break;
  }
  return best;
}

void run(benchmark::State& state, const char* planner) {
  static const auto reasoner = reasoning::make_reasoner();
  static const Recording rec = record(reasoner);
  const std::size_t half = rec.obs.size() / 2;
  YAML::Node config;
  apply_override(config, "replan_period_s=0.001");
  std::vector<double> wall, cpu;
  std::map<std::string, double> stage_ms;
  for (auto _ : state) {
    state.PauseTiming();
    auto policy = planning::make_policy(planner, {config, reasoner, 1, SensorDescription{}});
    policy->reset(rec.goal);
    for (std::size_t k = 0; k < half; ++k) policy->step(rec.obs[k]);
    const auto before = policy->stats();
    state.ResumeTiming();
    for (std::size_t k = half; k < rec.obs.size(); ++k) {
      const auto t0 = std::chrono::steady_clock::now();
      const double c0 = bench::thread_cpu_ms();
      benchmark::DoNotOptimize(policy->step(rec.obs[k]));
      cpu.push_back(bench::thread_cpu_ms() - c0);
      wall.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
    }
    for (const auto& [stage, total] : policy->stats().stage_ms) {
      const auto it = before.stage_ms.find(stage);
      stage_ms[stage] += total - (it == before.stage_ms.end() ? 0.0 : it->second);
    }
  }
  const double cycles = static_cast<double>(wall.size());
  state.counters["cycles_recorded"] = static_cast<double>(rec.obs.size());
  state.counters["wall_mean_ms"] = bench::mean(wall);
  state.counters["wall_p95_ms"] = bench::percentile(wall, 0.95);
  state.counters["wall_max_ms"] = bench::percentile(wall, 1.0);
  state.counters["cpu_mean_ms"] = bench::mean(cpu);
  state.counters["cpu_p95_ms"] = bench::percentile(cpu, 0.95);
  state.counters["cpu_max_ms"] = bench::percentile(cpu, 1.0);
  for (const auto& [stage, total] : stage_ms) state.counters[stage + "_ms"] = total / cycles;
  state.SetLabel(rec.house + " '" + rec.goal.category + "', timed cycles " + std::to_string(half) + ".." +
                 std::to_string(rec.obs.size() - 1));
}

void BM_SsrRecordedLargeHouse(benchmark::State& state) { run(state, "ssr"); }
void BM_SsrGeometricRecordedLargeHouse(benchmark::State& state) { run(state, "ssr_geometric"); }
void BM_TareRecordedLargeHouse(benchmark::State& state) { run(state, "tare"); }

BENCHMARK(BM_SsrRecordedLargeHouse)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(BM_SsrGeometricRecordedLargeHouse)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(BM_TareRecordedLargeHouse)->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace
