// SPDX-License-Identifier: Apache-2.0
#include "ssr/eval/summary.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <set>

#include "ssr/core/file_io.hpp"
#include "ssr/core/text_limits.hpp"
#include "ssr/eval/bounds.hpp"

namespace ssr::eval {
namespace {

using Json = nlohmann::ordered_json;

std::string fixed(double v, int digits) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

void add_milestone(PlannerSummary::Milestone& m, const FirstSight& sight) {
  if (!sight.reached()) return;
  ++m.reached;
  m.mean_step += sight.step;
  m.mean_path_length += sight.path_length;
}

void finish_milestone(PlannerSummary::Milestone& m) {
  if (m.reached == 0) return;
  m.mean_step /= m.reached;
  m.mean_path_length /= m.reached;
}

// "12 (4.0 %)" of `n` episodes.
std::string count_share(int count, int n) {
  return std::to_string(count) + " (" + fixed(n > 0 ? 100.0 * count / n : 0.0, 1) + " %)";
}

std::string milestone_cell(const PlannerSummary::Milestone& m, int episodes) {
  if (m.reached == 0) return "0 | - | -";
  return count_share(m.reached, episodes) + " | " + fixed(m.mean_step, 1) + " | " + fixed(m.mean_path_length, 1);
}

}  // namespace

std::string markdown_text(const std::string& name) {
  std::string out;
  for (const char c : printable(name, 200)) {
    if (c == '\\' || c == '`' || c == '[' || c == ']' || c == '<' || c == '>' || c == '&' || c == '|' ||
        c == '*' || c == '!')
      out += '\\';
    out += c;
  }
  return out;
}

std::string planner_table_label(const std::string& planner) { return markdown_text(bound_label(planner)); }

std::string failure_tables(const std::vector<PlannerSummary>& summaries) {
  std::vector<FailureClass> shown;
  for (const auto f : all_failure_classes()) {
    const bool any = std::any_of(summaries.begin(), summaries.end(), [&](const PlannerSummary& s) {
      const auto it = s.failures.find(f);
      return it != s.failures.end() && it->second > 0;
    });
    // The classes of the Habitat-style breakdown always show; parse errors and old, unclassified
    // results only when there are some.
    if (any || (f != FailureClass::kParseError && f != FailureClass::kUnclassified)) shown.push_back(f);
  }
  std::string md = "## How episodes ended (failure classes, from ground truth)\n\n| Method |";
  for (const auto f : shown) md.append(" ").append(to_string(f)).append(" |");
  md += " wrong stops at |\n|---|";
  for (std::size_t i = 0; i < shown.size(); ++i) md += "---:|";
  md += "---|\n";
  for (const auto& s : summaries) {
    md.append("| ").append(markdown_text(s.planner)).append(" |");
    for (const auto f : shown) {
      const auto it = s.failures.find(f);
      md.append(" ").append(count_share(it == s.failures.end() ? 0 : it->second, s.episodes)).append(" |");
    }
    std::vector<std::pair<int, std::string>> top;
    for (const auto& [category, count] : s.wrong_stopped_at) top.emplace_back(-count, category);
    std::sort(top.begin(), top.end());
    std::string at;
    for (std::size_t k = 0; k < top.size() && k < 4; ++k) {
      at += (k ? ", " : "") + markdown_text(top[k].second) + " " + std::to_string(-top[k].first);
    }
    md += " " + (at.empty() ? std::string("-") : at) + " |\n";
  }
  md += "\n## Finding apart from stopping\n\nEpisodes that reached each milestone, and the mean step and path length (m) "
        "at which they did.\n\n| Method | first true sighting | step | path | within 2 m of a view point | step | path | "
        "in a goal room | step | path |\n|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
  for (const auto& s : summaries) {
    md += "| " + markdown_text(s.planner) + " | " + milestone_cell(s.true_sighting, s.episodes) + " | " +
          milestone_cell(s.near_goal, s.episodes) + " | " + milestone_cell(s.goal_room, s.episodes) + " |\n";
  }
  md += "\nClasses (docs/evaluation.md §Failure classes): wrong_object = stopped at an object of another category that "
        "the detector labelled as the goal; phantom = at a false detection with no object; near_miss = at a real goal "
        "instance but not where it is in view; gave_up = stopped with no goal detection near; budget / stuck = the "
        "step budget ran out while moving / after hardly moving in the last 50 steps.\n";
  return md;
}

std::vector<PlannerSummary> summarize(const std::vector<EpisodeResult>& results,
                                      const std::vector<std::string>& planner_order) {
  std::map<std::string, std::vector<const EpisodeResult*>> by_planner;
  for (const auto& r : results) by_planner[r.planner].push_back(&r);
  for (auto& [planner, rs] : by_planner) {  // sums in one order: byte-identical for any --jobs
    std::stable_sort(rs.begin(), rs.end(), [](const auto* a, const auto* b) { return a->episode_id < b->episode_id; });
  }
  std::vector<std::string> order;
  for (const auto& p : planner_order) {
    if (by_planner.count(p) && std::find(order.begin(), order.end(), p) == order.end()) order.push_back(p);
  }
  for (const auto& [p, rs] : by_planner) {
    if (std::find(order.begin(), order.end(), p) == order.end()) order.push_back(p);
  }
  std::vector<PlannerSummary> out;
  for (const auto& name : order) {
    const auto& rs = by_planner[name];
    PlannerSummary s;
    s.planner = name;
    s.episodes = static_cast<int>(rs.size());
    double dts_sum = 0, p95_sum = 0, ms_weighted = 0;
    long total_steps = 0;
    for (const auto* r : rs) {
      const auto& m = r->metrics;
      s.successes += m.success ? 1 : 0;
      s.spl += m.spl;
      s.soft_spl += m.soft_spl;
      if (std::isfinite(m.dts)) dts_sum += m.dts;
      else ++s.dts_unreachable;
      s.mean_steps += m.steps;
      s.mean_collisions += m.collisions;
      s.mean_path_length += m.path_length;
      ms_weighted += m.planning_ms.mean * m.steps;
      total_steps += m.steps;
      p95_sum += m.planning_ms.p95;
      s.planning_ms_max = std::max(s.planning_ms_max, m.planning_ms.max);
      s.llm_wait_ms_p95 += m.llm_wait_ms.p95;
      s.llm_wait_ms_max = std::max(s.llm_wait_ms_max, m.llm_wait_ms.max);
      if (!r->parse_ok) ++s.misparsed;
      auto& c = s.categories[r->goal_category];
      ++c.episodes;
      c.successes += m.success ? 1 : 0;
      const auto& o = r->outcome;
      ++s.failures[o.failure];
      if (o.failure == FailureClass::kWrongObject) ++s.wrong_stopped_at[o.stopped_at];
      add_milestone(s.true_sighting, o.true_sighting);
      add_milestone(s.near_goal, o.near_goal);
      add_milestone(s.goal_room, o.goal_room);
    }
    for (auto* m : {&s.true_sighting, &s.near_goal, &s.goal_room}) finish_milestone(*m);
    const double n = std::max(1, s.episodes);
    s.sr = s.successes / n;
    s.spl /= n;
    s.soft_spl /= n;
    const int reachable = s.episodes - s.dts_unreachable;
    s.dts = reachable > 0 ? dts_sum / reachable : 0.0;
    s.mean_steps /= n;
    s.mean_collisions /= n;
    s.mean_path_length /= n;
    s.planning_ms_mean = total_steps > 0 ? ms_weighted / static_cast<double>(total_steps) : 0.0;
    s.planning_ms_p95 = p95_sum / n;
    s.llm_wait_ms_p95 /= n;
    for (auto& [cat, c] : s.categories) c.sr = c.episodes ? static_cast<double>(c.successes) / c.episodes : 0.0;
    out.push_back(std::move(s));
  }
  return out;
}

bool any_llm_wait(const std::vector<PlannerSummary>& summaries) {
  return std::any_of(summaries.begin(), summaries.end(), [](const PlannerSummary& s) { return s.llm_wait_ms_max > 0; });
}

std::string summary_to_json(const std::vector<PlannerSummary>& summaries) {
  Json planners = Json::array();
  for (const auto& s : summaries) {
    Json j;
    j["planner"] = s.planner;
    j["episodes"] = s.episodes;
    j["successes"] = s.successes;
    j["sr"] = s.sr;
    j["spl"] = s.spl;
    j["soft_spl"] = s.soft_spl;
    j["dts"] = s.dts;
    j["dts_unreachable"] = s.dts_unreachable;
    j["mean_steps"] = s.mean_steps;
    j["mean_collisions"] = s.mean_collisions;
    j["mean_path_length"] = s.mean_path_length;
    j["planning_ms_mean"] = s.planning_ms_mean;
    j["planning_ms_p95"] = s.planning_ms_p95;
    j["planning_ms_max"] = s.planning_ms_max;
    j["llm_wait_ms_p95"] = s.llm_wait_ms_p95;
    j["llm_wait_ms_max"] = s.llm_wait_ms_max;
    j["misparsed"] = s.misparsed;
    Json cats = Json::object();
    for (const auto& [cat, c] : s.categories) {
      cats[cat] = {{"episodes", c.episodes}, {"successes", c.successes}, {"sr", c.sr}};
    }
    j["categories"] = cats;
    Json failures = Json::object();
    for (const auto& [f, count] : s.failures) failures[to_string(f)] = count;
    j["failures"] = failures;
    j["wrong_stopped_at"] = s.wrong_stopped_at;
    for (const auto& [key, m] : milestones_by_key(s)) {
      j[key] = {{"reached", m->reached}, {"mean_step", m->mean_step}, {"mean_path_length", m->mean_path_length}};
    }
    planners.push_back(j);
  }
  Json root;
  root["format"] = "ssr-eval-summary/1";
  root["planners"] = planners;
  return root.dump(2) + "\n";
}

std::string summary_to_markdown(const std::vector<PlannerSummary>& summaries) {
  std::string md = "# Object navigation results\n\n";
  // Only a run that waited on an LLM gets the column, so kb summaries read as they always did.
  const bool waited = any_llm_wait(summaries);
  md += "| Method | Episodes | SR (%) | SPL | SoftSPL | DTS (m) | Steps | Collisions | Plan ms (mean) | Plan ms (p95) |";
  md += waited ? " LLM wait ms (p95) |\n" : "\n";
  md += "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|";
  md += waited ? "---:|\n" : "\n";
  for (const auto& s : summaries) {
    const std::string label = planner_table_label(s.planner);
    md += "| " + label + " | " + std::to_string(s.episodes) + " | " + fixed(100.0 * s.sr, 1) + " | " +
          fixed(s.spl, 3) + " | " + fixed(s.soft_spl, 3) + " | " + fixed(s.dts, 2) + " | " + fixed(s.mean_steps, 1) +
          " | " + fixed(s.mean_collisions, 1) + " | " + fixed(s.planning_ms_mean, 2) + " | " +
          fixed(s.planning_ms_p95, 2) + " |" + (waited ? " " + fixed(s.llm_wait_ms_p95, 2) + " |" : "") + "\n";
  }
  std::set<std::string> categories;
  for (const auto& s : summaries) {
    for (const auto& [cat, c] : s.categories) categories.insert(cat);
  }
  md += "\n## Success rate (%) per goal category\n\n| Method |";
  for (const auto& c : categories) md.append(" ").append(c).append(" |");
  md += "\n|---|";
  for (std::size_t i = 0; i < categories.size(); ++i) md += "---:|";
  md += "\n";
  for (const auto& s : summaries) {
    md.append("| ").append(markdown_text(s.planner)).append(" |");
    for (const auto& c : categories) {
      const auto it = s.categories.find(c);
      if (it == s.categories.end()) {
        md.append(" - |");
      } else {
        md.append(" ").append(fixed(100.0 * it->second.sr, 1)).append(" (");
        md.append(std::to_string(it->second.episodes)).append(") |");
      }
    }
    md += "\n";
  }
  md += "\n" + failure_tables(summaries);
  md += "\nSR: stopped within the success distance of a goal instance (geodesic to the nearest goal view\n"
        "cell <= tolerance). DTS: mean geodesic distance to the nearest goal view cell at the end.\n"
        "Per-category cells: SR (episodes). Definitions: docs/evaluation.md.\n";
  return md;
}

void write_summary_files(const std::filesystem::path& dir, const std::vector<PlannerSummary>& summaries) {
  write_file_atomic(dir / "summary.json", summary_to_json(summaries));
  write_file_atomic(dir / "summary.md", summary_to_markdown(summaries));
}

}  // namespace ssr::eval
