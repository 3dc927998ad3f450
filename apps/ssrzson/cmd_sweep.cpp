// SPDX-License-Identifier: Apache-2.0
// `ssrzson sweep`: an evaluation as a Slurm job array (write the batch script, submit it), and
// `sweep status DIR` / `sweep merge DIR` (docs/cluster.md).
#include <cstdio>
#include <memory>

#include "cli_parse.hpp"
#include "command.hpp"
#include "ssr/core/error.hpp"
#include "ssr/core/file_io.hpp"
#include "ssr/eval/commands.hpp"
#include "ssr/eval/report.hpp"
#include "ssr/eval/splits.hpp"
#include "ssr/eval/sweep.hpp"

namespace cmd_sweep {

struct Args {
  std::string episodes;
  std::string split;
  std::string planners;
  int shards = 0;
  int cpus_per_task = ssr::eval::SweepSpec{}.cpus_per_task;
  std::string time_limit = ssr::eval::SweepSpec{}.time_limit;
  std::string partition;
  std::string preset = "robot";
  std::vector<std::string> set;
  int max_steps = 0;
  std::string scenes_dir;
  std::string out;
  std::string ssrzson;
  bool submit = false;
  bool then_merge = false;
  std::string dir;        // status, merge
  std::string merge_out;  // merge
};

// --split NAME: its houses and episodes are generated into DIR/split, which every node reads, as
// `ssrzson episodes --split NAME --preset P` writes them. Kept once written: a rerun reuses them
// (and write_sweep refuses a folder that holds a sweep with another preset).
std::filesystem::path generate_split(const Args& args) {
  const auto dir = std::filesystem::absolute(args.out) / "split";
  const auto episodes = dir / "episodes.jsonl";
  ssr::eval::find_split(args.split);  // an unknown name fails before anything is written
  if (std::filesystem::exists(episodes)) {
    std::printf("using the %s split's episodes in %s\n", args.split.c_str(), episodes.c_str());
    return episodes;
  }
  ssr::make_directories(dir);
  ssr::eval::EpisodesCommand c;
  c.scenes = {dir / "houses"};
  c.out = episodes;
  c.split = args.split;
  c.preset = args.preset;
  const auto report = ssr::eval::run_episodes_command(c);
  std::printf("generated the %s split into %s\n%s", args.split.c_str(), dir.c_str(), report.summary().c_str());
  return episodes;
}

void write(const Args& args) {
  if ((args.episodes.empty() && args.split.empty()) || args.planners.empty() || args.shards == 0 || args.out.empty()) {
    throw ssr::Error(
        "sweep: give --episodes or --split, --planners, --shards and --out (or `sweep status DIR`, `sweep merge DIR`)");
  }
  ssr::eval::SweepSpec spec;
  spec.episodes = args.split.empty() ? std::filesystem::path(args.episodes) : generate_split(args);
  spec.planners = ssr::cli::split_list(args.planners, "--planners");
  spec.shards = args.shards;
  spec.cpus_per_task = args.cpus_per_task;
  spec.time_limit = args.time_limit;
  spec.partition = args.partition;
  spec.preset = args.preset;
  spec.overrides = args.set;
  if (args.max_steps > 0) spec.max_steps = args.max_steps;
  spec.scenes_dir = args.scenes_dir;
  spec.dir = args.out;
  spec.ssrzson = args.ssrzson.empty() ? std::filesystem::read_symlink("/proc/self/exe")
                                      : std::filesystem::absolute(args.ssrzson);
  spec = ssr::eval::write_sweep(spec);
  std::printf("wrote %s/sweep.sbatch: %d array tasks of %d CPUs, time limit %s, %zu episodes x %zu planners\n",
              spec.dir.c_str(), spec.shards, spec.cpus_per_task, spec.time_limit.c_str(), spec.episode_count,
              spec.planners.size());
  if (!args.submit) {
    std::printf("submit it with: sbatch %s/sweep.sbatch   (or rerun with --submit)\n", spec.dir.c_str());
    return;
  }
  const auto jobs = ssr::eval::submit_sweep(spec.dir, args.then_merge);
  std::printf("submitted job %s\n", jobs.array.c_str());
  if (!jobs.merge.empty()) {
    std::printf("submitted merge job %s (runs when every task has ended; log %s/logs/merge.log)\n", jobs.merge.c_str(),
                spec.dir.c_str());
  }
  std::printf("follow it with: ssrzson sweep status %s\n", spec.dir.c_str());
}

void setup(CLI::App& root) {
  auto args = std::make_shared<Args>();
  CLI::App* cmd = root.add_subcommand(
      "sweep",
      "Run an evaluation as a Slurm job array: write the batch script (and submit it with --submit); "
      "`sweep status DIR` and `sweep merge DIR` follow and join it");
  auto* episodes =
      cmd->add_option("--episodes", args->episodes, "episodes file (JSONL) or Habitat split file, as for eval");
  cmd->add_option("--split", args->split,
                  "a named split (" + ssr::eval::split_names() + "; docs/benchmark.md) instead: its houses and episodes are "
                  "generated into OUT/split for --preset, as `ssrzson episodes --split` writes them")
      ->excludes(episodes);
  cmd->add_option("--planners", args->planners, "comma-separated planners or variants, as for eval");
  cmd->add_option("--shards", args->shards, "array tasks; task k runs eval --shard k/N")->check(CLI::PositiveNumber);
  cmd->add_option("--cpus-per-task", args->cpus_per_task, "CPUs of each task (eval --jobs)")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  cmd->add_option("--time", args->time_limit, "time limit of each task (Slurm --time: H:M:S, D-H:M:S, ...)")
      ->capture_default_str();
  cmd->add_option("--partition", args->partition, "Slurm partition (default: the cluster's default)");
  cmd->add_option("--preset", args->preset, "benchmark preset, as for eval")->capture_default_str();
  cmd->add_option("--set", args->set, "override section.key=value, as for eval");
  cmd->add_option("--max-steps", args->max_steps, "step budget, as for eval")->check(CLI::PositiveNumber);
  cmd->add_option("--scenes-dir", args->scenes_dir, "Habitat datasets: scene folder, as for eval");
  cmd->add_option("--out", args->out, "sweep folder (shared by every node): script, shard results, logs");
  cmd->add_option("--ssrzson", args->ssrzson, "the ssrzson binary the tasks run (default: this one)");
  cmd->add_flag("--submit", args->submit, "submit the script with sbatch and print the job id");
  cmd->add_flag("--then-merge", args->then_merge,
                "with --submit: also submit `sweep merge DIR` to run when every task has ended (afterany)")
      ->needs("--submit");

  CLI::App* status = cmd->add_subcommand("status", "Which shards of a sweep are done, running, pending, missing or failing");
  status->add_option("dir", args->dir, "sweep folder")->required();
  status->callback([args] { std::fputs(ssr::eval::status_to_text(ssr::eval::sweep_status(args->dir)).c_str(), stdout); });

  CLI::App* merge = cmd->add_subcommand("merge", "Merge the shards of a finished sweep (refused while any is not done)");
  merge->add_option("dir", args->dir, "sweep folder")->required();
  merge->add_option("--out", args->merge_out, "merged output directory (default: DIR/merged)");
  merge->callback([args] {
    const std::filesystem::path out =
        args->merge_out.empty() ? std::filesystem::path(args->dir) / "merged" : std::filesystem::path(args->merge_out);
    ssr::eval::merge_sweep(args->dir, out);
    const auto report = ssr::eval::regenerate_report(out, ssr::eval::ReportOptions{});
    std::printf("merged the shards of %s into %s\n\n%s", args->dir.c_str(), out.c_str(),
                ssr::eval::report_to_markdown(report).c_str());
  });

  cmd->callback([cmd, args] {
    if (!cmd->get_subcommands().empty()) return;  // status or merge ran
    write(*args);
  });
}

ssr::cli::RegisterCommand reg(56, setup);

}  // namespace cmd_sweep
