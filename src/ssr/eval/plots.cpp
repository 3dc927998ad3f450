// SPDX-License-Identifier: Apache-2.0
#include "ssr/eval/plots.hpp"

#include <cairo.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "ssr/core/error.hpp"
#include "ssr/core/file_io.hpp"
#include "ssr/eval/plot_chart.hpp"
#include "ssr/eval/report.hpp"

namespace ssr::eval {
namespace {

namespace fs = std::filesystem;
using namespace plot_detail;

constexpr double kWilsonZ = 1.96;  // 95 % interval of a binomial proportion

// Wilson score interval of s successes in n trials, as fractions.
std::pair<double, double> wilson(int s, int n) {
  if (n <= 0) return {0, 0};
  const double p = static_cast<double>(s) / n, z2 = kWilsonZ * kWilsonZ;
  const double centre = (p + z2 / (2 * n)) / (1 + z2 / n);
  const double half = kWilsonZ * std::sqrt(p * (1 - p) / n + z2 / (4.0 * n * n)) / (1 + z2 / n);
  return {std::max(0.0, centre - half), std::min(1.0, centre + half)};
}

void check(const PlotOptions& o) {
  std::string error;
  if (!o.is_valid(&error)) throw Error("plot options: " + error);
}

std::vector<std::string> planner_names(const Report& report) {
  std::vector<std::string> out;
  for (const auto& s : report.summaries) out.push_back(s.planner);
  return out;
}

std::string subtitle(const Report& report) {
  return std::to_string(report.results) + " results; error bars: " +
         fixed(100.0 * report.options.bootstrap.confidence, 0) + " % bootstrap CI (" +
         std::to_string(report.options.bootstrap.resamples) + " resamples, seed " +
         std::to_string(report.options.bootstrap.seed) + ")";
}

// One bar per planner with its interval, labels under the bars.
void bar_panel(Chart& chart, const Chart::Panel& p, const std::vector<std::string>& names,
               const std::vector<Interval>& values, double scale, const std::string& y_label, int tick_digits,
               int label_digits) {
  chart.axes(p, y_label, "", tick_digits);
  const double group = (p.x1 - p.x0) / std::max<std::size_t>(1, names.size());
  // Names wider than their bar slot go on two staggered rows (each then has two slots of room),
  // shrunk further if even that is not enough (long variant names such as ssr+lambda2=0).
  bool stagger = false;
  for (const auto& n : names) stagger = stagger || chart.text_width(n, 13) > 0.95 * group;
  const double room = (stagger ? 2.0 : 1.0) * 0.95 * group;
  for (std::size_t k = 0; k < names.size(); ++k) {
    const double cx = p.x0 + group * (k + 0.5);
    const double half = group * kBarFill / 2;
    const auto& v = values[k];
    chart.planner_rect(cx - half, p.y_px(scale * v.estimate), cx + half, p.y1, k, names[k]);
    if (v.n > 0) chart.error_bar(cx, p.y_px(scale * v.lo), p.y_px(scale * v.hi));
    // Inside the hatched bar, so it never runs into the title above a 100 % bar.
    if (is_bound(names[k])) {
      const std::string kind = bound_kind(names[k]);  // "upper bound", or "bound" before the colon
      chart.text(cx, p.y_px(scale * v.estimate) + 18, kind.substr(0, kind.find(':')), Chart::kCenter, 12, true, 0x333333);
    }
    const double size = std::max(7.0, std::min(13.0, 13.0 * room / std::max(1.0, chart.text_width(names[k], 13))));
    chart.text(cx, p.y1 + (stagger && k % 2 == 1 ? 32 : 16), names[k], Chart::kCenter, size);
    chart.text(cx, p.y_px(scale * v.hi) - 12, fixed(scale * v.estimate, label_digits), Chart::kCenter, 12, true);
  }
}

constexpr double kRowPx = 26;        // one planner's row in the horizontal layout
constexpr double kRowAxisPx = 60;    // room under the rows for tick labels and the axis title
constexpr double kRowNameSize = 13;  // name font; shrunk to the name column if wider
constexpr double kRowValuePx = 56;   // room right of the longest bar for its value label

// Columns hold at most kMaxColumnPlanners, and their names, staggered over two rows, must fit
// under them at a readable size; otherwise one row per planner.
bool use_rows(const std::vector<std::string>& names, const PlotOptions& options) {
  if (names.size() > kMaxColumnPlanners) return true;
  Chart probe(options.width_px, 10, options.font_px);
  const double group = (options.width_px / 2.0 - kMarginPx - 30) / std::max<std::size_t>(1, names.size());
  for (const auto& n : names) {
    if (probe.text_width(n, 13) * 7.0 / 13.0 > 2 * 0.95 * group) return true;  // even 7 px would not fit
  }
  return false;
}

// One horizontal bar per planner with its interval: names right-aligned in a column on the left,
// the value right of the interval's end, x ticks and the axis title below.
void row_panel(Chart& chart, const Chart::Panel& p, const std::vector<std::string>& names,
               const std::vector<Interval>& values, double scale, const std::string& x_label, int tick_digits,
               int label_digits) {
  double widest = 0;
  std::vector<std::string> shown;
  for (const auto& n : names) {
    shown.push_back(bound_label(n));
    widest = std::max(widest, chart.text_width(shown.back(), kRowNameSize));
  }
  const double column = std::min(widest, 0.45 * (p.x1 - p.x0)) + 8;
  const double name_size = std::max(6.0, kRowNameSize * std::min(1.0, (column - 8) / std::max(1.0, widest)));
  const double x0 = p.x0 + column, x1 = p.x1 - kRowValuePx;
  auto x_px = [&](double v) { return x0 + (x1 - x0) * std::clamp(v / p.y_max, 0.0, 1.0); };
  cairo_t* cr = chart.cr();
  cairo_set_line_width(cr, 1.0);
  constexpr int kTicks = 5;
  for (int i = 0; i <= kTicks; ++i) {
    const double v = p.y_max * i / kTicks, x = x_px(v);
    set_rgb(cr, 0xdddddd);
    cairo_move_to(cr, x, p.y0);
    cairo_line_to(cr, x, p.y1);
    cairo_stroke(cr);
    chart.text(x, p.y1 + 14, fixed(v, tick_digits), Chart::kCenter, 12);
  }
  chart.text((x0 + x1) / 2, p.y1 + 38, x_label, Chart::kCenter, 14, true);
  const double row = (p.y1 - p.y0) / std::max<std::size_t>(1, names.size());
  for (std::size_t k = 0; k < names.size(); ++k) {
    const double cy = p.y0 + row * (k + 0.5), half = std::min(9.0, row * 0.35);
    const auto& v = values[k];
    chart.planner_rect(x0, cy - half, x_px(scale * v.estimate), cy + half, k, names[k]);
    if (v.n > 0) {
      set_rgb(cr, 0x111111);
      cairo_set_line_width(cr, 1.6);
      cairo_move_to(cr, x_px(scale * v.lo), cy);
      cairo_line_to(cr, x_px(scale * v.hi), cy);
      for (double x : {x_px(scale * v.lo), x_px(scale * v.hi)}) {
        cairo_move_to(cr, x, cy - kErrorCapPx);
        cairo_line_to(cr, x, cy + kErrorCapPx);
      }
      cairo_stroke(cr);
    }
    chart.text(x0 - 8, cy, shown[k], Chart::kRight, name_size);
    chart.text(x_px(scale * std::max(v.hi, v.estimate)) + 6, cy, fixed(scale * v.estimate, label_digits), Chart::kLeft, 12, true);
  }
  set_rgb(cr, 0x333333);
  cairo_set_line_width(cr, 1.5);
  cairo_move_to(cr, x0, p.y0);
  cairo_line_to(cr, x0, p.y1);
  cairo_line_to(cr, x1, p.y1);
  cairo_stroke(cr);
}

}  // namespace

bool PlotOptions::is_valid(std::string* error) const {
  if (width_px < 320 || height_px < 240) {
    if (error) *error = "plot size must be at least 320 x 240 px";
    return false;
  }
  if (distance_bins < 1 || min_bin_episodes < 1) {
    if (error) *error = "distance_bins and min_bin_episodes must be >= 1";
    return false;
  }
  if (!(font_px > 0)) {
    if (error) *error = "font_px must be > 0";
    return false;
  }
  return true;
}

std::vector<DistanceBin> distance_bins(const std::vector<EpisodeResult>& results,
                                       const std::vector<std::string>& planners, int bins, int min_episodes) {
  std::map<std::string, double> by_episode;
  for (const auto& r : results) by_episode[r.episode_id] = r.geodesic_distance;
  // Episodes sorted by distance (id breaks ties), then cut into equal-count runs by rank.
  std::vector<std::pair<double, std::string>> ranked;
  for (const auto& [id, v] : by_episode) ranked.emplace_back(v, id);
  std::sort(ranked.begin(), ranked.end());
  std::vector<DistanceBin> out;
  if (ranked.empty()) return out;
  const std::size_t n = ranked.size();
  const std::size_t most = std::max<std::size_t>(1, n / static_cast<std::size_t>(std::max(1, min_episodes)));
  const std::size_t count = std::min({static_cast<std::size_t>(std::max(1, bins)), n, most});
  std::map<std::string, std::size_t> bin_of;
  for (std::size_t b = 0; b < count; ++b) {
    const std::size_t first = b * n / count, last = (b + 1) * n / count;  // [first, last)
    DistanceBin bin;
    bin.lo = ranked[first].first;
    bin.hi = ranked[last - 1].first;
    bin.distinct_episodes = static_cast<int>(last - first);
    bin.episodes.assign(planners.size(), 0);
    bin.successes.assign(planners.size(), 0);
    for (std::size_t i = first; i < last; ++i) bin_of[ranked[i].second] = b;
    out.push_back(bin);
  }
  for (const auto& r : results) {
    const auto p = std::find(planners.begin(), planners.end(), r.planner);
    if (p == planners.end()) continue;
    auto& bin = out[bin_of.at(r.episode_id)];
    const auto k = static_cast<std::size_t>(p - planners.begin());
    ++bin.episodes[k];
    bin.successes[k] += r.metrics.success ? 1 : 0;
  }
  return out;
}

RenderedPlot render_sr_spl(const Report& report, const PlotOptions& options) {
  check(options);
  const auto names = planner_names(report);
  std::vector<Interval> sr, spl;
  for (const auto& i : report.intervals) {
    sr.push_back(i.sr);
    spl.push_back(i.spl);
  }
  const double mid = options.width_px / 2.0;
  const double top = kTitleBandPx + 20;
  RenderedPlot out;
  out.width = options.width_px;
  if (use_rows(names, options)) {
    out.height = std::max(options.height_px, static_cast<int>(top + kRowPx * names.size() + kRowAxisPx));
    Chart chart(out.width, out.height, options.font_px);
    chart.title("Success rate and SPL per planner", subtitle(report));
    const double bottom = out.height - kRowAxisPx;
    row_panel(chart, {10, mid - 20, top, bottom, 100.0}, names, sr, 100.0, "SR (%)", 0, 1);
    row_panel(chart, {mid + 10, options.width_px - 10.0, top, bottom, 1.0}, names, spl, 1.0, "SPL", 1, 3);
    out.png = chart.png();
    out.texts = chart.texts();
    return out;
  }
  out.height = options.height_px;
  Chart chart(out.width, out.height, options.font_px);
  chart.title("Success rate and SPL per planner", subtitle(report));
  const double bottom = options.height_px - 50.0;
  bar_panel(chart, {kMarginPx, mid - 30, top, bottom, 100.0}, names, sr, 100.0, "SR (%)", 0, 1);
  bar_panel(chart, {mid + kMarginPx - 10, options.width_px - 30.0, top, bottom, 1.0}, names, spl, 1.0, "SPL", 1, 3);
  out.png = chart.png();
  out.texts = chart.texts();
  return out;
}

std::string render_sr_spl_png(const Report& report, const PlotOptions& options) { return render_sr_spl(report, options).png; }

std::string render_success_vs_distance_png(const Report& report, const std::vector<EpisodeResult>& results,
                                           const PlotOptions& options) {
  check(options);
  Chart chart(options.width_px, options.height_px, options.font_px);
  const auto names = planner_names(report);
  const auto bins = distance_bins(results, names, options.distance_bins, options.min_bin_episodes);
  chart.title("Success rate vs. geodesic start distance",
              "equal-count bins of >= " + std::to_string(options.min_bin_episodes) +
                  " episodes; whiskers: 95 % Wilson interval; planners side by side within a bin");
  const Chart::Panel p{kMarginPx + 10, options.width_px - 30.0, kTitleBandPx + kLegendBandPx + 10,
                       options.height_px - 80.0, 100.0};
  chart.legend(kTitleBandPx + kLegendBandPx / 2, names);
  chart.axes(p, "SR (%)", "", 0);
  chart.text((p.x0 + p.x1) / 2, p.y1 + 58, "geodesic distance start -> goal (m): bin range, episodes per bin",
             Chart::kCenter, options.font_px, true);
  const double slot = (p.x1 - p.x0) / std::max<std::size_t>(1, bins.size());
  for (std::size_t b = 0; b < bins.size(); ++b) {
    const double cx = p.x0 + slot * (b + 0.5);
    const std::string range = bins[b].hi - bins[b].lo < 0.05 ? fixed(bins[b].lo, 1)
                                                              : fixed(bins[b].lo, 1) + "-" + fixed(bins[b].hi, 1);
    chart.text(cx, p.y1 + 16, range, Chart::kCenter, 13);
    chart.text(cx, p.y1 + 32, "n=" + std::to_string(bins[b].distinct_episodes), Chart::kCenter, 11, false, 0x666666);
  }
  // Each planner at its own offset in the bin, so equal values never hide each other.
  const double spread = std::min(0.7 * slot, 16.0 * static_cast<double>(names.size()));
  const auto x_of = [&](std::size_t b, std::size_t k) {
    const double offset = names.size() < 2 ? 0.0 : spread * (static_cast<double>(k) / (names.size() - 1) - 0.5);
    return p.x0 + slot * (b + 0.5) + offset;
  };
  cairo_t* cr = chart.cr();
  for (std::size_t k = 0; k < names.size(); ++k) {
    const std::uint32_t rgb = planner_rgb(k, names[k]);
    const bool bound = is_bound(names[k]);
    std::vector<std::pair<double, double>> points;
    for (std::size_t b = 0; b < bins.size(); ++b) {
      if (bins[b].episodes[k] == 0) continue;
      const auto [lo, hi] = wilson(bins[b].successes[k], bins[b].episodes[k]);
      chart.error_bar(x_of(b, k), p.y_px(100 * lo), p.y_px(100 * hi), rgb);
      points.emplace_back(x_of(b, k), p.y_px(100.0 * bins[b].successes[k] / bins[b].episodes[k]));
    }
    for (std::size_t i = 1; i < points.size(); ++i) {
      if (bound) {
        chart.dashed_line(points[i - 1].first, points[i - 1].second, points[i].first, points[i].second, rgb, 2.0);
        continue;
      }
      set_rgb(cr, rgb);
      cairo_set_line_width(cr, 2.5);
      cairo_move_to(cr, points[i - 1].first, points[i - 1].second);
      cairo_line_to(cr, points[i].first, points[i].second);
      cairo_stroke(cr);
    }
    for (const auto& [x, y] : points) {
      cairo_new_path(cr);
      cairo_arc(cr, x, y, 5, 0, 2 * M_PI);
      set_rgb(cr, bound ? 0xffffff : rgb);
      cairo_fill_preserve(cr);
      set_rgb(cr, bound ? rgb : 0xffffff);
      cairo_set_line_width(cr, 1.5);
      cairo_stroke(cr);
    }
  }
  return chart.png();
}

std::string render_per_category_sr_png(const Report& report, const PlotOptions& options) {
  check(options);
  Chart chart(options.width_px, options.height_px, options.font_px);
  chart.title("Success rate per goal category",
              "bars: planners (value on each bar); under a group: its goal category and episodes n");
  const auto names = planner_names(report);
  std::set<std::string> category_set;
  for (const auto& s : report.summaries) {
    for (const auto& [c, v] : s.categories) category_set.insert(c);
  }
  const std::vector<std::string> categories(category_set.begin(), category_set.end());
  const Chart::Panel p{kMarginPx + 10, options.width_px - 30.0, kTitleBandPx + kLegendBandPx + 24,
                       options.height_px - 80.0, 100.0};
  chart.legend(kTitleBandPx + kLegendBandPx / 2, names);
  chart.axes(p, "SR (%)", "", 0);
  chart.text((p.x0 + p.x1) / 2, p.y1 + 58, "goal category", Chart::kCenter, options.font_px, true);
  const double group = (p.x1 - p.x0) / std::max<std::size_t>(1, categories.size());
  const double bar = group * kBarFill / std::max<std::size_t>(1, names.size());
  const double value_font = std::clamp(bar * 0.45, 7.0, 11.0);
  for (std::size_t c = 0; c < categories.size(); ++c) {
    const double gx = p.x0 + group * c + group * (1 - kBarFill) / 2;
    int n_lo = 1 << 30, n_hi = 0;
    for (std::size_t k = 0; k < names.size(); ++k) {
      const auto it = report.summaries[k].categories.find(categories[c]);
      if (it == report.summaries[k].categories.end()) continue;
      n_lo = std::min(n_lo, it->second.episodes);
      n_hi = std::max(n_hi, it->second.episodes);
      const double top = p.y_px(100.0 * it->second.sr);
      chart.planner_rect(gx + bar * k, top, gx + bar * (k + 1) - 1, p.y1, k, names[k]);
      chart.text(gx + bar * (k + 0.5), top - 8, fixed(100.0 * it->second.sr, 0), Chart::kCenter, value_font, true);
    }
    chart.text(p.x0 + group * (c + 0.5), p.y1 + 16, categories[c], Chart::kCenter, 13);
    if (n_hi > 0) {
      chart.text(p.x0 + group * (c + 0.5), p.y1 + 32,
                 "n=" + (n_lo == n_hi ? std::to_string(n_hi) : std::to_string(n_lo) + "-" + std::to_string(n_hi)),
                 Chart::kCenter, 11, false, 0x666666);
    }
  }
  return chart.png();
}

std::vector<fs::path> write_plots(const fs::path& dir, const Report& report, const std::vector<EpisodeResult>& results,
                                  const PlotOptions& options) {
  const std::vector<std::pair<fs::path, std::string>> files = {
      {dir / "sr_spl.png", render_sr_spl_png(report, options)},
      {dir / "success_vs_distance.png", render_success_vs_distance_png(report, results, options)},
      {dir / "per_category_sr.png", render_per_category_sr_png(report, options)}};
  std::vector<std::pair<fs::path, std::string>> all = files;
  if (!report.paired.empty()) all.emplace_back(dir / "paired_difference.png", render_paired_difference_png(report, options));
  std::vector<fs::path> out;
  for (const auto& [path, bytes] : all) {
    write_file_atomic(path, bytes);
    out.push_back(path);
  }
  return out;
}

}  // namespace ssr::eval
