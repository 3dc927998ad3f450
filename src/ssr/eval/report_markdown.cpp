// SPDX-License-Identifier: Apache-2.0
// summary.md: Table I layout with bootstrap intervals, per-category SR, paired comparison, notes.
#include <cstdio>
#include <set>

#include "ssr/core/text_limits.hpp"
#include "ssr/eval/report.hpp"

namespace ssr::eval {
namespace {


// A planner name in a code span, as before, when it has only plain characters (every planner
// and variant label ssrzson makes); any other name as escaped text (a backtick would end the span).
std::string code(const std::string& name) {
  const bool plain = !name.empty() && name.size() <= 200 &&
                     name.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ"
                                            "0123456789_+=.,:-") == std::string::npos;
  return plain ? "`" + name + "`" : markdown_text(name);
}

std::string fixed(double v, int digits) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

// "62.3 [56.7, 68.0]" with every number multiplied by `scale`.
std::string with_ci(const Interval& i, int digits, double scale = 1.0) {
  if (i.n == 0) return "-";
  return fixed(scale * i.estimate, digits) + " [" + fixed(scale * i.lo, digits) + ", " + fixed(scale * i.hi, digits) + "]";
}

std::string signed_ci(const Interval& i, int digits, double scale = 1.0) {
  if (i.n == 0) return "-";
  auto s = [&](double v) {
    std::string out(v > 0 ? "+" : "");
    out += fixed(scale * v, digits);
    return out;
  };
  return s(i.estimate) + " [" + s(i.lo) + ", " + s(i.hi) + "]";
}

std::string main_table(const Report& report) {
  const std::string ci = fixed(100.0 * report.options.bootstrap.confidence, 0) + " % CI";
  const bool waited = any_llm_wait(report.summaries);  // the column only where an LLM was waited on
  std::string md = "| Method | Episodes (houses) | SR (%) [" + ci + "] | SPL [" + ci + "] | SoftSPL [" + ci + "] | DTS (m) [" + ci +
                   "] | Steps | Plan ms (p95) |" + (waited ? " LLM wait ms (p95) |" : "") +
                   "\n|---|---:|---:|---:|---:|---:|---:|---:|" + (waited ? "---:|" : "") + "\n";
  for (std::size_t k = 0; k < report.summaries.size(); ++k) {
    const auto& s = report.summaries[k];
    const auto& i = report.intervals[k];
    const std::string label = planner_table_label(s.planner);
    md += "| " + label + " | " + std::to_string(s.episodes) + " (" + std::to_string(i.sr.houses) + ") | " +
          with_ci(i.sr, 1, 100.0) + " | " +
          with_ci(i.spl, 3) + " | " + with_ci(i.soft_spl, 3) + " | " + with_ci(i.dts, 2) + " | " +
          fixed(s.mean_steps, 1) + " | " + fixed(s.planning_ms_p95, 2) + " |" +
          (waited ? " " + fixed(s.llm_wait_ms_p95, 2) + " |" : "") + "\n";
  }
  return md;
}

std::string category_table(const Report& report) {
  std::set<std::string> categories;
  for (const auto& s : report.summaries) {
    for (const auto& [cat, c] : s.categories) categories.insert(cat);
  }
  std::string out = "| Method |";
  for (const auto& c : categories) out.append(" ").append(markdown_text(c)).append(" |");
  out += "\n|---|";
  for (std::size_t i = 0; i < categories.size(); ++i) out += "---:|";
  out += "\n";
  for (const auto& s : report.summaries) {
    out.append("| ").append(markdown_text(s.planner)).append(" |");
    for (const auto& c : categories) {
      const auto it = s.categories.find(c);
      if (it == s.categories.end()) out += " - |";
      else out.append(" ").append(fixed(100.0 * it->second.sr, 1)).append(" (").append(std::to_string(it->second.episodes)).append(") |");
    }
    out += "\n";
  }
  return out;
}

std::string paired_table(const Report& report) {
  const std::string ref = code(report.options.reference);
  if (report.paired.empty()) {
    return "No results for " + ref + " (or no other planner): paired comparison skipped.\n";
  }
  std::string out = "Differences are " + ref + " minus the method on the episodes both ran (positive: " + ref +
                    " did better).\n\n| Method | Pairs (houses) | ΔSR (pp) [CI] | SR verdict | ΔSPL [CI] | SPL verdict |\n"
                    "|---|---:|---:|---|---:|---|\n";
  for (const auto& p : report.paired) {
    const std::string planner = markdown_text(p.planner);
    const std::string reference = markdown_text(report.options.reference);
    out += "| " + planner + " | " + std::to_string(p.pairs) + " (" + std::to_string(p.sr_diff.houses) + ") | " +
           signed_ci(p.sr_diff, 1, 100.0) + " | " + paired_verdict(p.sr_diff, reference, planner) + " | " +
           signed_ci(p.spl_diff, 3) + " | " + paired_verdict(p.spl_diff, reference, planner) + " |\n";
  }
  return out;
}

}  // namespace

std::string report_to_markdown(const Report& report) {
  const auto& b = report.options.bootstrap;
  std::string md = "# Object navigation results\n\n" + main_table(report);
  md += "\n## Success rate (%) per goal category\n\nCells: SR (episodes).\n\n" + category_table(report);
  md += "\n" + failure_tables(report.summaries);
  md += "\n## Paired comparison against " + code(report.options.reference) + "\n\n" + paired_table(report);
  md += "\n## Notes\n\n";
  md += "- " + std::to_string(report.results) + " result lines (planner x episode) over " +
        std::to_string(report.summaries.size()) + " planner(s)";
  if (report.torn_lines) md += "; " + std::to_string(report.torn_lines) + " torn last line dropped";
  md += ".\n";
  const bool by_house = b.unit == ResampleUnit::kHouse;
  md += "- Intervals: percentile bootstrap over " +
        std::string(by_house ? "houses (each resample draws houses with replacement and keeps a house's episodes "
                               "together)"
                             : "episodes") +
        ", " + std::to_string(b.resamples) + " resamples, " + fixed(100.0 * b.confidence, 0) + " % two-sided, seed " +
        std::to_string(b.seed) + "; the paired comparison resamples " + (by_house ? "houses" : "episodes") +
        " of pairs. `report --resample episodes` gives the episode bootstrap.\n";
  md += "- SR: stopped within the success distance of a goal instance. SPL/SoftSPL: Habitat definitions. DTS: "
        "geodesic distance to the nearest goal view cell at the end (episodes whose end is unreachable left out). "
        "Plan ms (p95): mean over episodes of each episode's p95 planning time" +
        std::string(any_llm_wait(report.summaries)
                        ? "; LLM wait ms (p95): the same for the part of it spent waiting on an LLM.\n"
                        : ".\n");
  if (report.programs.size() == 1) md += "- Written by " + code(report.programs.front()) + ".\n";
  if (report.programs.size() > 1) {
    md += "- Written by " + std::to_string(report.programs.size()) +
          " builds, so the results may mix versions of the code:";
    for (const auto& p : report.programs) md += " " + code(p);
    md += ".\n";
  }
  md += "- Definitions: docs/evaluation.md; how to read this file: docs/reports.md.\n";
  return md;
}

}  // namespace ssr::eval
