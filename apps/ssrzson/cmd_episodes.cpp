// SPDX-License-Identifier: Apache-2.0
// `ssrzson episodes`: generate a benchmark episode file (optionally generating the houses too).
#include <cstdio>
#include <memory>

#include "cli_parse.hpp"
#include "command.hpp"
#include "ssr/eval/commands.hpp"
#include "ssr/eval/splits.hpp"

namespace cmd_episodes {

struct Args {
  std::vector<std::string> scenes;
  std::string out;
  int per_scene = 5;
  std::uint64_t seed = 0;
  std::string categories;
  int generate = 0;
  std::string size = "medium";
  std::string preset = "robot";
  std::string from;
  std::string scenes_dir;
  std::string split;
};

void setup(CLI::App& root) {
  auto args = std::make_shared<Args>();
  CLI::App* cmd =
      root.add_subcommand("episodes", "Generate benchmark episodes (JSONL) from scenes");
  auto* scenes = cmd->add_option(
      "--scenes", args->scenes,
      "scene files and/or directories of *.json (with --generate: the directory to write "
      "houses into)");
  auto* from = cmd->add_option(
      "--from", args->from,
      "convert a Habitat ObjectNav dataset (split file .../val/val.json.gz) instead");
  scenes->excludes(from);
  cmd->add_option(
      "--scenes-dir", args->scenes_dir,
      "with --from: the folder scene_id paths are relative to (default: scene_datasets/ beside the "
      "datasets/ folder)");
  cmd->add_option("--out", args->out, "episodes file to write (JSONL)")->required();
  auto* per_scene = cmd->add_option("--per-scene", args->per_scene, "episodes per scene")
                        ->check(CLI::Range(1, 10000))
                        ->capture_default_str();
  auto* seed = cmd->add_option("--seed", args->seed, "seed for starts, goals and phrasings")
                   ->check(ssr::cli::strict_unsigned())
                   ->capture_default_str();
  cmd->add_option("--categories", args->categories,
                  "comma-separated goal categories (default: the 6 HM3D ones)");
  auto* generate = cmd->add_option("--generate", args->generate,
                                   "first generate N houses (seeds seed..seed+N-1) into --scenes DIR")
                       ->check(CLI::Range(0, 10000));
  auto* size = cmd->add_option("--size", args->size, "house size for --generate: small, medium, large")
      ->capture_default_str();
  auto* split = cmd->add_option(
      "--split", args->split,
      "a named split (" + ssr::eval::split_names() + "; docs/benchmark.md): its houses are generated into --scenes DIR and "
      "its recipe fixes the house seeds, size, --per-scene and --seed; every episode is tagged NAME/VERSION");
  for (auto* fixed_by_split : {from, per_scene, seed, generate, size}) split->excludes(fixed_by_split);
  cmd->add_option("--preset", args->preset,
                  "benchmark preset (robot, habitat or a YAML file): goal view points are seen "
                  "from its camera height, "
                  "so starts and shortest paths depend on it; evaluate with the same preset")
      ->capture_default_str();
  cmd->callback([args] {
    ssr::eval::EpisodesCommand c;
    for (const auto& s : args->scenes) c.scenes.emplace_back(s);
    c.out = args->out;
    c.generation.per_scene = args->per_scene;
    c.generation.seed = args->seed;
    if (!args->categories.empty())
      c.generation.categories = ssr::cli::split_list(args->categories, "--categories");
    c.generate = args->generate;
    c.house_size = args->size;
    c.preset = args->preset;
    c.from = args->from;
    c.scenes_dir = args->scenes_dir;
    c.split = args->split;
    if (c.from.empty() && c.scenes.empty()) throw ssr::Error("episodes: give --scenes or --from");
    const auto report = ssr::eval::run_episodes_command(c);
    std::printf("wrote %s\n%s", args->out.c_str(), report.summary().c_str());
  });
}

ssr::cli::RegisterCommand reg(30, setup);

}  // namespace cmd_episodes
