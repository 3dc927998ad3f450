// SPDX-License-Identifier: Apache-2.0
#include "ssr/eval/report.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "report_fixtures.hpp"
#include "ssr/core/error.hpp"
#include "ssr/core/file_io.hpp"
#include "support/test_support.hpp"

namespace ssr::eval {
namespace {

namespace fs = std::filesystem;
using testing::make_result;

// ssr succeeds on episodes 0..29 of 40; frontier on 0..19; twin copies ssr exactly.
std::vector<EpisodeResult> three_planners() {
  std::vector<EpisodeResult> out;
  for (int i = 0; i < 40; ++i) {
    const std::string id = testing::episode_name(i);
    const std::string cat = i % 2 ? "chair" : "bed";
    out.push_back(make_result("ssr", id, i < 30, i < 30 ? 0.8 : 0.0, cat, 2.0 + i * 0.25));
    out.push_back(make_result("frontier", id, i < 20, i < 20 ? 0.5 : 0.0, cat, 2.0 + i * 0.25));
    out.push_back(make_result("twin", id, i < 30, i < 30 ? 0.8 : 0.0, cat, 2.0 + i * 0.25));
  }
  return out;
}

TEST(Report, IntervalsAndPairedComparison) {
  ReportOptions options;
  options.plots = false;
  const auto report = build_report(three_planners(), {"ssr", "frontier", "twin"}, options);
  ASSERT_EQ(report.intervals.size(), 3u);
  EXPECT_EQ(report.intervals[0].planner, "ssr");
  EXPECT_DOUBLE_EQ(report.intervals[0].sr.estimate, 0.75);
  EXPECT_DOUBLE_EQ(report.intervals[0].spl.estimate, 0.6);
  EXPECT_TRUE(report.intervals[0].sr.contains(0.75));
  EXPECT_DOUBLE_EQ(report.intervals[1].sr.estimate, 0.5);
  ASSERT_EQ(report.paired.size(), 2u);
  const auto& vs_frontier = report.paired[0];
  EXPECT_EQ(vs_frontier.planner, "frontier");
  EXPECT_EQ(vs_frontier.pairs, 40);
  EXPECT_DOUBLE_EQ(vs_frontier.sr_diff.estimate, 0.25);
  EXPECT_GT(vs_frontier.sr_diff.lo, 0.0);  // ssr wins every disagreement
  EXPECT_EQ(paired_verdict(vs_frontier.sr_diff, "ssr", "frontier"), "ssr better (CI excludes 0)");
  const auto& vs_twin = report.paired[1];
  EXPECT_DOUBLE_EQ(vs_twin.sr_diff.lo, 0.0);
  EXPECT_DOUBLE_EQ(vs_twin.sr_diff.hi, 0.0);
  EXPECT_DOUBLE_EQ(vs_twin.spl_diff.hi, 0.0);
  EXPECT_EQ(paired_verdict(vs_twin.spl_diff, "ssr", "twin"), "no clear difference (CI contains 0)");
}

TEST(Report, PairsOnlyCommonEpisodesAndSkipsWithoutReference) {
  auto results = three_planners();
  results.push_back(make_result("frontier", "extra", true, 1.0));
  const auto report = build_report(results, {}, {});
  EXPECT_EQ(report.summaries[0].planner, "frontier");  // alphabetical without an order
  EXPECT_EQ(report.paired[0].pairs, 40);
  std::vector<EpisodeResult> no_ssr;
  for (const auto& r : results) {
    if (r.planner != "ssr") no_ssr.push_back(r);
  }
  const auto skipped = build_report(no_ssr, {}, {});
  EXPECT_TRUE(skipped.paired.empty());
  EXPECT_NE(report_to_markdown(skipped).find("paired comparison skipped"), std::string::npos);
}

TEST(Report, MarkdownHasTableOneLayoutAndNotes) {
  ReportOptions options;
  options.bootstrap.resamples = 500;
  options.bootstrap.seed = 17;
  const auto report = build_report(three_planners(), {"ssr", "frontier", "twin"}, options);
  const auto md = report_to_markdown(report);
  EXPECT_NE(md.find("| Method | Episodes (houses) | SR (%) [95 % CI] | SPL [95 % CI] |"), std::string::npos) << md;
  EXPECT_NE(md.find("| ssr | 40 (40) | 75.0 ["), std::string::npos) << md;
  EXPECT_NE(md.find("Plan ms (p95)"), std::string::npos);
  EXPECT_NE(md.find("## Success rate (%) per goal category"), std::string::npos);
  EXPECT_NE(md.find("| bed | chair |"), std::string::npos) << md;
  EXPECT_NE(md.find("| frontier | 40 (40) | +25.0 ["), std::string::npos) << md;
  EXPECT_NE(md.find("500 resamples"), std::string::npos);
  EXPECT_NE(md.find("seed 17"), std::string::npos);
  EXPECT_NE(md.find("120 result lines"), std::string::npos);
}

TEST(Report, MarkdownSaysWhichBuildsWroteTheResults) {
  ReportOptions options;
  options.bootstrap.resamples = 100;
  auto report = build_report(three_planners(), {"ssr"}, options);
  EXPECT_EQ(report_to_markdown(report).find("Written by"), std::string::npos);  // a run.json before the key
  report.programs = {"ssrzson 0.2.0 (git 1a2b)"};
  EXPECT_NE(report_to_markdown(report).find("- Written by ssrzson 0.2.0 (git 1a2b).\n"), std::string::npos)
      << report_to_markdown(report);
  report.programs.push_back("ssrzson 0.2.0 (git 3c4d-dirty)");
  EXPECT_NE(report_to_markdown(report).find("- Written by 2 builds, so the results may mix versions of the code: "
                                            "ssrzson 0.2.0 (git 1a2b) ssrzson 0.2.0 (git 3c4d-dirty).\n"),
            std::string::npos)
      << report_to_markdown(report);
}

TEST(Report, MarkdownShowsNamesFromResultsFilesAsText) {
  // Planner and category names come from episodes.jsonl, which someone else may have written.
  const std::string planner = "x](javascript:alert(1)) <img src=x onerror=alert(1)> | `y`\n# z";
  const std::string category = "![t](http://tracker.example/p.png)";
  std::vector<EpisodeResult> results{make_result(planner, "e0", true, 1.0, category),
                                     make_result("ssr", "e0", true, 1.0, category)};
  ReportOptions options;
  options.bootstrap.resamples = 20;
  options.reference = planner;
  const auto md = report_to_markdown(build_report(results, {planner, "ssr"}, options));
  const std::string shown = "x\\](javascript:alert(1)) \\<img src=x onerror=alert(1)\\> \\| \\`y\\`\\\\x0a# z";
  EXPECT_NE(md.find("| " + shown + " | 1 (1) |"), std::string::npos) << md;
  EXPECT_NE(md.find("## Paired comparison against " + shown + "\n"), std::string::npos) << md;
  EXPECT_NE(md.find("| \\!\\[t\\](http://tracker.example/p.png) |"), std::string::npos) << md;
  EXPECT_EQ(md.find("<img"), md.find("\\<img") + 1);  // escaped: no inline HTML
  EXPECT_EQ(md.find("]("), md.find("\\](") + 1);  // every "](" is escaped: no link can form
}

TEST(Report, MarkdownMarksTheBoundsThatReadGroundTruth) {
  std::vector<EpisodeResult> results{make_result("oracle", "e0", true, 1.0, "bed"),
                                     make_result("room_oracle+lambda2=0", "e0", true, 1.0, "bed"),
                                     make_result("ssr", "e0", true, 1.0, "bed")};
  ReportOptions options;
  options.bootstrap.resamples = 20;
  const auto md = report_to_markdown(build_report(results, {"oracle", "room_oracle+lambda2=0", "ssr"}, options));
  EXPECT_NE(md.find("| oracle (upper bound) | 1 (1) |"), std::string::npos) << md;
  EXPECT_NE(md.find("| room_oracle+lambda2=0 (bound: true rooms) | 1 (1) |"), std::string::npos) << md;
  EXPECT_NE(md.find("| ssr | 1 (1) |"), std::string::npos) << md;
}

TEST(Report, AnUnknownReferenceAskedForIsRefused) {
  ReportOptions options;
  options.bootstrap.resamples = 20;
  options.reference = "nosuch";
  EXPECT_NO_THROW(build_report(three_planners(), {}, options));  // the default may be absent
  options.reference_required = true;
  EXPECT_NE(test_support::error_of([&] { build_report(three_planners(), {}, options); })
                .find("--reference: \"nosuch\": no results of this planner (planners: "),
            std::string::npos);
}

TEST(Report, JsonKeepsSummaryAndAddsIntervals) {
  const auto report = build_report(three_planners(), {"ssr"}, {});
  const auto j = nlohmann::json::parse(report_to_json(report));
  EXPECT_EQ(j["format"], "ssr-eval-summary/1");
  EXPECT_EQ(j["planners"][0]["planner"], "ssr");
  EXPECT_EQ(j["bootstrap"]["resamples"], 2000);
  EXPECT_DOUBLE_EQ(j["intervals"][0]["sr"]["estimate"].get<double>(), 0.75);
  EXPECT_EQ(j["paired"][0]["pairs"], 40);
  EXPECT_EQ(j["paired"][0]["sr_verdict"], "ssr better (CI excludes 0)");
}

TEST(Report, DeterministicForSeed) {
  const auto a = report_to_json(build_report(three_planners(), {}, {}));
  const auto b = report_to_json(build_report(three_planners(), {}, {}));
  EXPECT_EQ(a, b);
}

TEST(Report, RegenerateWritesFilesAndToleratesTornLastLine) {
  const auto dir = test_support::scratch_dir("report_test_regen");
  std::string text;
  for (const auto& r : three_planners()) text += result_to_json_line(r) + "\n";
  write_file_atomic(dir / "episodes.jsonl", text + "{\"planner\": \"ss");
  ReportOptions options;
  options.bootstrap.resamples = 200;
  std::vector<fs::path> written;
  const auto report = regenerate_report(dir, options, &written);
  EXPECT_EQ(report.torn_lines, 1);
  EXPECT_EQ(report.results, 120u);
  EXPECT_EQ(written.size(), 6u);
  for (const char* f : {"summary.json", "summary.md", "sr_spl.png", "success_vs_distance.png", "per_category_sr.png",
                        "paired_difference.png"}) {
    EXPECT_TRUE(fs::is_regular_file(dir / f)) << f;
  }
  EXPECT_NE(read_file(dir / "summary.md").find("torn last line dropped"), std::string::npos);
  fs::remove_all(dir);
}

TEST(Report, RegenerateRejectsMissingEmptyAndCorruptFiles) {
  const auto dir = test_support::scratch_dir("report_test_bad");
  auto message = [&] {
    try {
      regenerate_report(dir, {}, nullptr);
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message().find("episodes.jsonl not found"), std::string::npos);
  write_file_atomic(dir / "episodes.jsonl", "");
  EXPECT_NE(message().find("holds no complete result line"), std::string::npos);
  write_file_atomic(dir / "episodes.jsonl", "{\"planner\"");
  EXPECT_NE(message().find("its only line is torn"), std::string::npos);
  const std::string good = result_to_json_line(make_result("ssr", "e0", true, 1.0));
  write_file_atomic(dir / "episodes.jsonl", good + "\nnot json\n" + good + "\n");
  EXPECT_NE(message().find("episodes.jsonl:2"), std::string::npos) << message();
  EXPECT_NE(message().find("malformed"), std::string::npos);
  EXPECT_THROW(regenerate_report(dir / "nope", {}, nullptr), Error);
  fs::remove_all(dir);
}

TEST(Report, InvalidOptionsThrow) {
  ReportOptions o;
  o.distance_bins = 0;
  EXPECT_THROW(build_report(three_planners(), {}, o), Error);
  o = {};
  o.bootstrap.resamples = -1;
  EXPECT_THROW(build_report(three_planners(), {}, o), Error);
}

}  // namespace
}  // namespace ssr::eval
