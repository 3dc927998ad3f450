// SPDX-License-Identifier: Apache-2.0
// Numeric flags parsed strictly, counts bounded, unknown names refused, error messages of sane
// length: each case was accepted (or echoed 100 KB) before.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "cli/cli_runner.hpp"
#include "ssr/core/file_io.hpp"
#include "support/test_support.hpp"

namespace strict_flags_cli {

namespace fs = std::filesystem;
using ssr::testing::CliRun;
using ssr::testing::run_cli;

const std::string kScene = std::string(SSR_SOURCE_DIR) + "/tests/data/scenes/two_rooms.json";

void expect_exit2(const std::string& args, const std::string& expected_text) {
  const CliRun run = run_cli(args);
  EXPECT_EQ(run.exit_code, 2) << args << "\n" << run.output;
  EXPECT_EQ(run.output.rfind("error: ", 0), 0u) << args << "\n" << run.output;
  EXPECT_NE(run.output.find(expected_text), std::string::npos) << args << "\n" << run.output;
}

TEST(StrictFlags, SeedsDoNotWrapAround) {
  // -1 and 2^64 both became 18446744073709551615.
  for (const char* seed : {"-1", "18446744073709551616", "1e3", "0x10", ""}) {
    expect_exit2(std::string("scene generate --seed '") + seed + "' --out /dev/null", "must be an integer in [0, 2^64)");
  }
  EXPECT_EQ(run_cli("scene generate --seed 18446744073709551615 --out /dev/null").exit_code, 0);
}

TEST(StrictFlags, CountsAreBounded) {
  expect_exit2("episodes --scenes " + kScene + " --per-scene 1000000000 --out /dev/null", "--per-scene");
  expect_exit2("episodes --scenes /tmp --generate 99999999 --out /dev/null", "--generate");
  expect_exit2("report /tmp --bootstrap 2000000000", "--bootstrap");
  expect_exit2("run --scene " + kScene + " --instruction 'find the tv' --planner random --llm-timeout 1e9",
               "--llm-timeout");
}

TEST(StrictFlags, UnknownNamesAreRefused) {
  expect_exit2("scene goals " + kScene + " --category unicorn", "--category: \"unicorn\": no object of this category");
  expect_exit2("config --section ''", "unknown section");
}

TEST(StrictFlags, AnUnknownReportReferenceIsRefused) {
  const auto dir = ssr::test_support::absent_scratch_path("strict_report");
  ASSERT_EQ(run_cli("episodes --scenes " + kScene + " --per-scene 1 --out " + (dir / "e.jsonl").string()).exit_code, 0);
  ASSERT_EQ(run_cli("eval --planners random --max-steps 20 --jobs 1 --episodes " + (dir / "e.jsonl").string() +
                    " --out " + (dir / "out").string())
                .exit_code,
            0);
  expect_exit2("report " + (dir / "out").string() + " --reference nosuch --no-plots",
               "--reference: \"nosuch\": no results of this planner (planners: random)");
  EXPECT_EQ(run_cli("report " + (dir / "out").string() + " --no-plots").exit_code, 0);  // default reference absent
  fs::remove_all(dir);
}

TEST(StrictFlags, ErrorMessagesAreCutAndShowControlCharactersEscaped) {
  // A 100 KB value was echoed whole, escape sequences included.
  const std::string value = "\x1b[2J" + std::string(100000, 'v');
  const CliRun run = run_cli("run --scene " + kScene + " --instruction 'find the tv' --planner '" + value + "'");
  EXPECT_EQ(run.exit_code, 2) << run.output.substr(0, 300);
  EXPECT_LT(run.output.size(), 3000u);
  EXPECT_EQ(run.output.find('\x1b'), std::string::npos);
}

}  // namespace strict_flags_cli
