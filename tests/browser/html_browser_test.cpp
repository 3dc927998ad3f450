// SPDX-License-Identifier: Apache-2.0
// Loads a generated HTML replay in headless Chromium and checks that it rendered: screenshots at
// three steps are not blank and differ as the robot moves, the legend lists every palette layer
// in its palette colour, the colours the legend names for the start, robot and goal occur in
// the drawn map, and the page reports no script error. Skipped (with the reason) when
// /usr/bin/chromium is not installed; CI installs it through scripts/install-deps.sh --dev.
// ctest label `browser` (the sanitizer suite skips it).
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <sstream>

#include "eval/replay_fixture.hpp"
#include "ssr/core/file_io.hpp"
#include "ssr/eval/png_image.hpp"
#include "ssr/sim/palette.hpp"
#include "support/test_support.hpp"

namespace ssr::eval {
namespace {

namespace fs = std::filesystem;

constexpr const char* kChromium = "/usr/bin/chromium";
constexpr int kBrowserTimeoutS = 60;
constexpr int kWindowWidth = 1300;
constexpr int kWindowHeight = 900;
constexpr int kMinInkPixels = 20000;     // a drawn floor plan covers far more than this
constexpr int kMinChangedPixels = 200;   // the path and robot of a multi-metre move

// Built with append: GCC 12 warns falsely on "literal" + std::string at -O3.
std::string quoted(const fs::path& p) { return std::string("'").append(p.string()).append("'"); }

class Browser {
 public:
  explicit Browser(const fs::path& work) : work_(work) {}
  // Runs chromium with `action` (e.g. --screenshot=F or --dump-dom) on `url`; returns stdout.
  std::string run(const std::string& action, const std::string& url, const std::string& tag) {
    const fs::path profile = work_ / std::string("profile_").append(tag);
    fs::create_directories(profile);
    const fs::path out = work_ / std::string(tag).append(".out");
    const fs::path err = work_ / std::string(tag).append(".err");
    std::ostringstream cmd;
    cmd << "timeout " << kBrowserTimeoutS << " " << kChromium
        << " --headless --no-sandbox --disable-gpu --disable-quic --no-first-run"
           " --disable-background-networking --disable-component-update --disable-sync"
           " --disable-dev-shm-usage --hide-scrollbars --window-size="
        << kWindowWidth << "," << kWindowHeight << " --user-data-dir=" << quoted(profile)
        << " --enable-logging=stderr --v=0 " << action << " '" << url << "' > " << quoted(out) << " 2> " << quoted(err);
    const int rc = std::system(cmd.str().c_str());
    stderr_ = fs::exists(err) ? read_file(err) : "";
    EXPECT_EQ(rc, 0) << cmd.str() << "\n" << stderr_;
    return fs::exists(out) ? read_file(out) : "";
  }
  const std::string& last_stderr() const { return stderr_; }

 private:
  fs::path work_;
  std::string stderr_;
};

int ink_pixels(const RasterImage& img) {
  int n = 0;
  for (auto p : img.pixels) n += (p & 0xffffff) != 0xffffff && (p & 0xffffff) != 0xfafafa;
  return n;
}

// Pixels within `tol` per channel of `rgb`, in columns [x0, x1).
int color_pixels(const RasterImage& img, std::uint32_t rgb, int x0, int x1, int tol = 10) {
  int n = 0;
  for (int y = 0; y < img.height; ++y) {
    for (int x = std::max(0, x0); x < std::min(img.width, x1); ++x) {
      const std::uint32_t p = img.at(x, y);
      bool close = true;
      for (int shift : {16, 8, 0}) {
        close = close && std::abs(static_cast<int>((p >> shift) & 255) - static_cast<int>((rgb >> shift) & 255)) <= tol;
      }
      n += close;
    }
  }
  return n;
}

// The canvas's width attribute as the page set it (from the dumped DOM).
int canvas_width(const std::string& dom) {
  const std::string key = "<canvas id=\"plan\" width=\"";
  const auto at = dom.find(key);
  return at == std::string::npos ? 0 : std::atoi(dom.c_str() + at + key.size());
}

int changed_pixels(const RasterImage& a, const RasterImage& b) {
  int n = 0;
  for (std::size_t i = 0; i < a.pixels.size(); ++i) n += a.pixels[i] != b.pixels[i];
  return n;
}

TEST(HtmlBrowser, ReplayRendersAndSliderMovesTheRobot) {
  if (!fs::exists(kChromium)) {
    GTEST_SKIP() << kChromium << " not found: install Debian's `chromium` (scripts/install-deps.sh --dev) to run "
                 << "the headless-browser check of the HTML replay";
  }
  const fs::path work = fs::temp_directory_path() / std::string("ssr_browser_test_").append(std::to_string(::getpid()));
  fs::remove_all(work);
  fs::create_directories(work);
  auto f = testing::make_replay_fixture();
  ASSERT_GT(f.run.positions.size(), 5u);
  const fs::path page = work / "replay.html";
  write_html_replay(page, f.truth->scene(), f.episode, f.run, f.recorder);
  const int last = static_cast<int>(f.run.positions.size()) - 1;
  const std::string url = std::string("file://").append(page.string());
  const std::string step_last = std::string("?step=").append(std::to_string(last));
  Browser browser(work);

  const std::string dom = browser.run("--dump-dom", url + step_last, "dom");
  EXPECT_NE(dom.find(std::string("<title>replay ok step ").append(std::to_string(last)).append("</title>")),
            std::string::npos)
      << dom.substr(0, 400);
  EXPECT_NE(dom.find("<div id=\"status\">ok</div>"), std::string::npos);
  EXPECT_EQ(browser.last_stderr().find("Uncaught"), std::string::npos) << browser.last_stderr();
  EXPECT_EQ(browser.last_stderr().find(":CONSOLE"), std::string::npos) << browser.last_stderr();

  // The legend names every palette layer the page draws, each with its palette colour (goal view
  // cells and detected-object outlines are drawn only in the PNG pictures).
  for (const auto& layer : sim::palette()) {
    if (layer.key == "goal_view" || layer.key == "detected_object") continue;
    EXPECT_NE(dom.find(std::string("data-key=\"").append(layer.key).append("\" data-color=\"").append(sim::css_hex(layer.rgb))),
              std::string::npos)
        << "legend lacks " << layer.key;
  }
  const int map_width = canvas_width(dom);
  ASSERT_GT(map_width, 200) << dom.substr(0, 400);

  const int middle = last / 2;
  std::vector<RasterImage> shots;
  for (const int step : {0, middle, last}) {
    const std::string tag = std::string("step").append(std::to_string(step));
    const fs::path shot = work / std::string(tag).append(".png");
    browser.run(std::string("--screenshot=").append(shot.string()), url + "?step=" + std::to_string(step), tag);
    shots.push_back(read_png(shot));
  }
  for (const auto& shot : shots) {
    ASSERT_EQ(shot.width, shots[0].width);
    ASSERT_EQ(shot.height, shots[0].height);
    EXPECT_GT(ink_pixels(shot), kMinInkPixels);
  }
  EXPECT_GT(changed_pixels(shots[0], shots[1]), kMinChangedPixels);
  EXPECT_GT(changed_pixels(shots[1], shots[2]), kMinChangedPixels);
  // Colours the legend shows occur in the map itself (the canvas: body margin 12 px + border 1).
  const int map_x0 = 13, map_x1 = 13 + map_width;
  for (const char* key : {"start", "robot", "goal_object"}) {
    EXPECT_GT(color_pixels(shots[2], sim::layer_style(key).rgb, map_x0, map_x1), 10) << key << " not drawn in the map";
  }
  EXPECT_GT(color_pixels(shots[2], sim::path_ramp().stops.back(), map_x0, map_x1, 24), 5) << "late path not drawn";
  // Kept on failure (and with SSR_KEEP_TEST_OUTPUT set) so the screenshots can be looked at.
  if (!HasFailure() && !std::getenv("SSR_KEEP_TEST_OUTPUT")) fs::remove_all(work);
  else std::printf("browser test output kept in %s\n", work.string().c_str());
}

TEST(HtmlBrowser, HostileNamesShowAsTextAndRunNothing) {
  if (!fs::exists(kChromium)) GTEST_SKIP() << kChromium << " not found (scripts/install-deps.sh --dev)";
  const fs::path work = test_support::scratch_dir("browser_hostile");
  auto f = testing::make_replay_fixture(20);
  // Each payload marks <body> if it runs; the scene name once ran its onerror in Chromium.
  sim::Scene scene = f.truth->scene();
  scene.name = "<img src=x onerror=\"document.body.dataset.pwned='scene'\">";
  Episode episode = f.episode;
  episode.id = "</script><script>document.body.dataset.pwned='id'</script>";
  episode.goal_category = "<iframe srcdoc=\"<script>parent.document.body.dataset.pwned='category'</script>\"></iframe>";
  f.run.result.planner = "<svg onload=\"document.body.dataset.pwned='planner'\"></svg>";
  f.run.result.parsed_category = episode.goal_category;
  const fs::path page = work / "hostile.html";
  write_html_replay(page, scene, episode, f.run, f.recorder);
  Browser browser(work);
  const std::string dom = browser.run("--dump-dom", std::string("file://").append(page.string()), "hostile");
  EXPECT_NE(dom.find("<div id=\"status\">ok</div>"), std::string::npos) << dom.substr(0, 600);
  // A payload that ran set data-pwned on <body> (the names themselves say "dataset.pwned").
  EXPECT_EQ(dom.find("data-pwned"), std::string::npos) << dom.substr(0, 1200);
  // The header shows every name as text: no element was made of one.
  const auto header_at = dom.find("<div id=\"header\">");
  ASSERT_NE(header_at, std::string::npos);
  const std::string header = dom.substr(header_at, dom.find("</div>", header_at) - header_at);
  for (const char* tag : {"<img", "<svg", "<iframe", "<script"}) EXPECT_EQ(header.find(tag), std::string::npos) << header;
  EXPECT_NE(header.find("&lt;img src=x onerror="), std::string::npos) << header;
  EXPECT_NE(header.find("&lt;svg onload="), std::string::npos) << header;
  EXPECT_NE(header.find("&lt;/script&gt;&lt;script&gt;"), std::string::npos) << header;
  EXPECT_NE(header.find("&lt;iframe srcdoc="), std::string::npos) << header;
  if (!HasFailure()) fs::remove_all(work);
}

}  // namespace
}  // namespace ssr::eval
