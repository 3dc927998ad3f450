// `ssrzson merge`: combine shard output directories into one.
#include <cstdio>
#include <memory>

#include "command.hpp"
#include "ssr/eval/commands.hpp"

namespace {

struct Args {
  std::vector<std::string> inputs;
  std::string out;
};

void setup(CLI::App& root) {
  auto args = std::make_shared<Args>();
  CLI::App* cmd = root.add_subcommand("merge", "Combine `eval --shard` output directories");
  cmd->add_option("dirs", args->inputs, "shard output directories")->required();
  cmd->add_option("--out", args->out, "merged output directory")->required();
  cmd->callback([args] {
    std::vector<std::filesystem::path> inputs(args->inputs.begin(), args->inputs.end());
    const auto summaries = ssr::eval::merge_runs(inputs, args->out);
    std::printf("merged %zu directories into %s\n\n%s", inputs.size(), args->out.c_str(),
                ssr::eval::summary_table(summaries).c_str());
  });
}

ssr::cli::RegisterCommand reg(55, setup);

}  // namespace
