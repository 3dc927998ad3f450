// SPDX-License-Identifier: Apache-2.0
#pragma once
// Aggregates per-episode results into per-planner numbers: DIR/summary.json and DIR/summary.md
// (the paper's Table I layout plus per-category SR). Regenerable from episodes.jsonl alone.
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "ssr/eval/result.hpp"

namespace ssr::eval {

struct CategorySummary {
  int episodes = 0;
  int successes = 0;
  double sr = 0;
};

struct PlannerSummary {
  std::string planner;
  int episodes = 0;
  int successes = 0;
  double sr = 0;                ///< fraction in [0, 1] (summary.md shows percent)
  double spl = 0;
  double soft_spl = 0;
  double dts = 0;               ///< mean over episodes whose end is reachable
  int dts_unreachable = 0;      ///< episodes left out of dts (end not connected to a goal)
  double mean_steps = 0;
  double mean_collisions = 0;
  double mean_path_length = 0;
  double planning_ms_mean = 0;  ///< step-weighted mean of per-step planning time
  double planning_ms_p95 = 0;   ///< mean over episodes of each episode's p95
  double planning_ms_max = 0;   ///< max over all steps
  double llm_wait_ms_p95 = 0;   ///< mean over episodes of each episode's p95 LLM wait (part of planning)
  double llm_wait_ms_max = 0;   ///< max over all steps
  int misparsed = 0;            ///< parsed category != goal category (incl. parse errors)
  std::map<std::string, CategorySummary> categories;
  std::map<FailureClass, int> failures;        ///< episodes per failure class (success included)
  std::map<std::string, int> wrong_stopped_at; ///< wrong_object episodes per true category stopped at
  /// Finding apart from stopping: episodes that reached each milestone, and the mean step and path
  /// length at which they did (over those episodes).
  struct Milestone {
    int reached = 0;
    double mean_step = 0;
    double mean_path_length = 0;
  };
  Milestone true_sighting, near_goal, goal_room;
};

/// One summary per planner, in `planner_order` first, then any others alphabetically.
std::vector<PlannerSummary> summarize(const std::vector<EpisodeResult>& results,
                                      const std::vector<std::string>& planner_order = {});

/// A name from a results file (planner, category) as literal Markdown text: the punctuation that
/// could open a link, an image, inline HTML, a code span or a new table cell is backslash-escaped,
/// and control characters (a newline would end a table row) are shown as \xNN.
std::string markdown_text(const std::string& name);
/// A planner's name in a results table: markdown_text, with the bounds that read ground truth
/// marked ("oracle (upper bound)", "room_oracle... (bound: true rooms)", "room_oracle_seen... (bound:
/// true rooms where seen)").
std::string planner_table_label(const std::string& planner);

/// True when some step of some planner waited on an LLM (the tables then show "LLM wait ms (p95)").
bool any_llm_wait(const std::vector<PlannerSummary>& summaries);
std::string summary_to_json(const std::vector<PlannerSummary>& summaries);
std::string summary_to_markdown(const std::vector<PlannerSummary>& summaries);
/// The failure-class table and the finding-vs-stopping table (both Markdown), shared by summary.md
/// and report's summary.md.
std::string failure_tables(const std::vector<PlannerSummary>& summaries);
/// Writes DIR/summary.json and DIR/summary.md atomically.
void write_summary_files(const std::filesystem::path& dir, const std::vector<PlannerSummary>& summaries);

}  // namespace ssr::eval
