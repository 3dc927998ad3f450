// SPDX-License-Identifier: Apache-2.0
// `ssrzson planners`: the planners `run --planner` and `eval --planners` accept.
#include <algorithm>
#include <cstdio>

#include "command.hpp"
#include "ssr/planning/policy.hpp"

namespace cmd_planners {

void setup(CLI::App& root) {
  CLI::App* cmd =
      root.add_subcommand("planners", "List the planners (names for --planner / --planners)");
  cmd->callback([] {
    auto planners = ssr::planning::registered_policies();
    std::sort(planners.begin(), planners.end(),
              [](const auto& a, const auto& b) { return a.name < b.name; });
    std::size_t width = 6;
    for (const auto& p : planners) width = std::max(width, p.name.size());
    for (const auto& p : planners)
      std::printf("%-*s  %s\n", static_cast<int>(width), p.name.c_str(), p.description.c_str());
    std::printf("%-*s  %s\n", static_cast<int>(width), "oracle",
                "EVALUATION ONLY: an upper bound that reads the ground truth (shortest path to the "
                "goal); not a "
                "deployable planner");
    std::printf("%-*s  %s\n", static_cast<int>(width), "room_oracle",
                "EVALUATION ONLY: a bound, ssr with the room look-ahead fed the true room types "
                "(reads ground truth); not a deployable planner");
    std::printf("%-*s  %s\n", static_cast<int>(width), "room_oracle_seen",
                "EVALUATION ONLY: room_oracle told the true room type only where its own map has seen");
    std::printf("%-*s  %s\n", static_cast<int>(width), "room_oracle_seen_next_door",
                "EVALUATION ONLY: room_oracle_seen with the layout prior next to the rooms it has seen");
  });
}

ssr::cli::RegisterCommand reg(58, setup);

}  // namespace cmd_planners
