// SPDX-License-Identifier: Apache-2.0
#include "ssr/eval/html_replay.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <regex>
#include <nlohmann/json.hpp>

#include "replay_fixture.hpp"
#include "ssr/core/error.hpp"
#include "ssr/core/file_io.hpp"
#include "ssr/sim/palette.hpp"
#include "support/test_support.hpp"

namespace ssr::eval {
namespace {

// Counts cycles it was asked for a snapshot and labels each snapshot with the call number.
class CountingPolicy : public planning::Policy {
 public:
  void reset(const Goal&) override {}
  Command step(const Observation&) override { return {}; }
  planning::PlannerStats stats() const override { return {}; }
  planning::PlannerSnapshot snapshot() const override {
    planning::PlannerSnapshot s;
    s.mode = "call" + std::to_string(++calls_);
    return s;
  }
  mutable int calls_ = 0;
};

std::size_t count(const std::string& text, const std::string& needle) {
  std::size_t n = 0;
  for (auto at = text.find(needle); at != std::string::npos; at = text.find(needle, at + 1)) ++n;
  return n;
}

TEST(HtmlReplay, RunLengthEncodingRoundTrips) {
  const std::vector<std::uint8_t> cells = {0, 0, 1, 2, 2, 2};
  EXPECT_EQ(run_length_encode(cells), (std::vector<int>{0, 2, 1, 1, 2, 3}));
  EXPECT_EQ(run_length_decode(run_length_encode(cells)), cells);
  EXPECT_TRUE(run_length_encode({}).empty());
  EXPECT_THROW(run_length_decode({1}), Error);
  EXPECT_THROW(run_length_decode({300, 1}), Error);
}

TEST(HtmlReplay, RecorderKeepsEveryKthSnapshotAndTheLast) {
  ReplayOptions options;
  options.snapshot_every = 3;
  ReplayRecorder recorder(options);
  CountingPolicy policy;
  for (int cycle = 0; cycle <= 7; ++cycle) {
    Observation obs;
    if (cycle == 4) obs.detections.push_back({"chair", 0.9, {1, 2, 0.5}, 40});
    recorder.on_step(cycle, obs, policy);
  }
  recorder.on_end(7, policy);
  recorder.on_end(7, policy);  // no duplicate
  ASSERT_EQ(recorder.frames().size(), 4u);
  EXPECT_EQ(recorder.frames()[0].cycle, 0);
  EXPECT_EQ(recorder.frames()[1].cycle, 3);
  EXPECT_EQ(recorder.frames()[2].cycle, 6);
  EXPECT_EQ(recorder.frames()[3].cycle, 7);
  EXPECT_EQ(policy.calls_, 4);  // snapshots are only taken when kept
  ASSERT_EQ(recorder.detections().size(), 1u);
  EXPECT_EQ(recorder.detections()[0].cycle, 4);
  options.snapshot_every = 0;
  EXPECT_THROW(ReplayRecorder{options}, Error);
}

TEST(HtmlReplay, ReplayPathIsSafeAndCreatesTheDirectory) {
  const auto dir = test_support::absent_scratch_path("replay_path");
  const auto p = replay_path(dir, "ssr@no/llm", "house 01-3");
  EXPECT_EQ(p, dir / "ssr@no%2Fllm" / "house%2001-3.html");
  EXPECT_TRUE(std::filesystem::is_directory(dir / "ssr@no%2Fllm"));
  EXPECT_EQ(replay_path(dir, "..", "x").parent_path(), dir / "%2E.");
  EXPECT_EQ(replay_path(dir, "ssr+close_look=true", ".hidden").filename(), "%2Ehidden.html");
  // Ids that differ only where the old rule wrote '_' once shared (and overwrote) one file.
  EXPECT_NE(replay_path(dir, "p", "a/b"), replay_path(dir, "p", "a_b"));
  EXPECT_NE(replay_path(dir, "p", "a b"), replay_path(dir, "p", "a_b"));
  const std::string long_id(300, 'x');
  const auto long_path = replay_path(dir, "p", long_id);
  EXPECT_LE(long_path.filename().string().size(), 255u);
  EXPECT_NE(long_path, replay_path(dir, "p", long_id + "y"));
  std::filesystem::remove_all(dir);
}

TEST(HtmlReplay, JsonHoldsPathStepsFramesAndCompressedMap) {
  auto f = testing::make_replay_fixture();
  planning::PlannerSnapshot s;
  s.map = {{-1.0, -2.0}, 0.5, 4, 2, {0, 0, 1, 1, 1, 2, 0, 0}};
  s.regions.push_back({{{0, 0}, {2, 2}}, "active", 0.5});
  s.points["viewpoints_final"].push_back({{1.0, 1.0}, 0.25});
  f.recorder.add_frame({0, s});
  const auto j = nlohmann::json::parse(replay_json(f.truth->scene(), f.episode, f.run, f.recorder));
  EXPECT_EQ(j["format"], "ssr-replay/1");
  EXPECT_EQ(j["positions"].size(), f.run.positions.size());
  EXPECT_EQ(j["steps"].size(), f.run.steps.size());
  EXPECT_EQ(j["scene"]["walls"].size(), f.truth->scene().walls.size());
  EXPECT_EQ(j["episode"]["goal_category"], f.episode.goal_category);
  const auto& frame = j["frames"].back();
  EXPECT_EQ(frame["cycle"], 0);
  EXPECT_EQ(frame["map"]["rle"].get<std::vector<int>>(), (std::vector<int>{0, 2, 1, 3, 2, 1, 0, 2}));
  EXPECT_EQ(frame["regions"][0][2], "active");
  EXPECT_DOUBLE_EQ(frame["points"]["viewpoints_final"][0][2].get<double>(), 0.25);
  EXPECT_GT(f.run.positions.size(), 5u);  // the robot moved
}

TEST(HtmlReplay, RunnerFeedsTheRecorderEveryCycle) {
  const auto f = testing::make_replay_fixture();
  const auto& frames = f.recorder.frames();
  ASSERT_FALSE(frames.empty());
  const int last_cycle = f.run.steps.back().cycle;
  EXPECT_EQ(frames.front().cycle, 0);
  EXPECT_EQ(frames.back().cycle, last_cycle);
  // Every 5th cycle plus the last one.
  EXPECT_EQ(static_cast<int>(frames.size()), last_cycle / 5 + 1 + (last_cycle % 5 != 0 ? 1 : 0));
  for (const auto& frame : frames) EXPECT_GT(frame.snapshot.map.width, 0) << frame.cycle;  // frontier maps
  // The map grows: more known cells at the end than at the start.
  auto known = [](const planning::MapSnapshot& m) {
    int n = 0;
    for (auto c : m.cells) n += c != 0;
    return n;
  };
  EXPECT_GT(known(frames.back().snapshot.map), known(frames.front().snapshot.map));
  int detections = 0;
  for (const auto& s : f.run.steps) detections += s.detections;
  int recorded = 0;
  for (const auto& d : f.recorder.detections()) recorded += static_cast<int>(d.detections.size());
  EXPECT_EQ(recorded, detections);
}

TEST(HtmlReplay, PageIsSelfContainedAndScriptSafe) {
  auto f = testing::make_replay_fixture();
  f.episode.instruction = "find </script><b>it</b> ü";
  const auto page = html_replay(f.truth->scene(), f.episode, f.run, f.recorder);
  EXPECT_EQ(page.find("http://"), std::string::npos);
  EXPECT_EQ(page.find("https://"), std::string::npos);
  EXPECT_EQ(page.find("src="), std::string::npos);  // no external scripts or images
  EXPECT_EQ(count(page, "</script>"), 1u);          // the instruction cannot close the script
  EXPECT_NE(page.find("<canvas id=\"plan\""), std::string::npos);
  EXPECT_NE(page.find("id=\"slider\""), std::string::npos);
  EXPECT_NE(page.find("id=\"play\""), std::string::npos);
  EXPECT_EQ(page.find("/*SSR_REPLAY_DATA*/"), std::string::npos);
  for (unsigned char c : page) EXPECT_LT(c, 0x80);  // non-ASCII is \u-escaped
  const auto path = test_support::scratch_dir("replay_page") / "replay.html";
  write_html_replay(path, f.truth->scene(), f.episode, f.run, f.recorder);
  EXPECT_EQ(read_file(path), page);
  std::filesystem::remove(path);
}

// The page and the PNG renderers read one palette: the page carries palette_json() verbatim,
// rooms and objects carry the PNG's colours, and the template itself names no hue (every
// colour literal left in it is a neutral grey for walls, outlines and page chrome).
TEST(HtmlReplay, PageAndPngsShareOnePalette) {
  auto f = testing::make_replay_fixture();
  const auto page = html_replay(f.truth->scene(), f.episode, f.run, f.recorder);
  EXPECT_EQ(page.find("/*SSR_PALETTE*/"), std::string::npos);
  const std::string declared = "const PALETTE = " + sim::palette_json() + ";";
  EXPECT_NE(page.find(declared), std::string::npos);
  const auto data = nlohmann::json::parse(replay_json(f.truth->scene(), f.episode, f.run, f.recorder));
  const auto& scene = f.truth->scene();
  ASSERT_EQ(data["scene"]["rooms"].size(), scene.rooms.size());
  const auto hex = [](const sim::Rgba& c) {
    const auto ch = [](double v) { return static_cast<std::uint32_t>(std::lround(v * 255)); };
    return sim::css_hex(ch(c.r) << 16 | ch(c.g) << 8 | ch(c.b));
  };
  for (std::size_t i = 0; i < scene.rooms.size(); ++i) {
    EXPECT_EQ(data["scene"]["rooms"][i]["color"], hex(sim::room_color(scene.rooms[i].type)));
  }
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    EXPECT_EQ(data["scene"]["objects"][i]["color"], hex(sim::category_color(scene.objects[i].category)));
  }
  const std::string& tpl = replay_page_template();
  const std::regex literal("#([0-9a-fA-F]{6}|[0-9a-fA-F]{3})\\b");
  int literals = 0;
  for (auto it = std::sregex_iterator(tpl.begin(), tpl.end(), literal); it != std::sregex_iterator(); ++it, ++literals) {
    std::string h = (*it)[1].str();
    if (h.size() == 3) h = {h[0], h[0], h[1], h[1], h[2], h[2]};
    EXPECT_TRUE(h.substr(0, 2) == h.substr(2, 2) && h.substr(2, 2) == h.substr(4, 2))
        << "colour #" << h << " in the page template: hues belong in ssr/sim/palette.cpp";
  }
  EXPECT_GT(literals, 0);
}

}  // namespace
}  // namespace ssr::eval
