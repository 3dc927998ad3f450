// SPDX-License-Identifier: Apache-2.0
// paired_difference.png: for every planner P, the reference R's advantage R - P on the episodes
// both ran (ΔSR in percentage points, ΔSPL), a dot at the estimate and a whisker over the
// paired bootstrap interval; a whisker clear of the zero line is a difference beyond noise.
#include <cairo.h>

#include <algorithm>
#include <cmath>

#include "ssr/eval/plot_chart.hpp"
#include "ssr/eval/plots.hpp"
#include "ssr/eval/report.hpp"

namespace ssr::eval {
namespace {

using namespace plot_detail;

constexpr double kNameSize = 13;           // planner names; shrunk to the name column if wider
constexpr double kMaxNameColumn = 0.3;     // of the image width
constexpr double kValueColumnPx = 190;  // room for "+0.144 [-0.104, +0.410]"

std::string signed_fixed(double v, int digits) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%+.*f", digits, v);
  return buf;
}

struct Row {
  std::string planner;
  std::uint32_t rgb;
  Interval diff;
  int pairs;
};

// One horizontal panel [x0, x1] x [y0, y1]: a zero line, one row per planner.
void diff_panel(Chart& chart, double x0, double x1, double y0, double y1, const std::vector<Row>& rows, double scale,
                const std::string& axis, int digits) {
  double reach = 0;
  for (const auto& r : rows) reach = std::max({reach, std::abs(scale * r.diff.lo), std::abs(scale * r.diff.hi)});
  reach = reach > 0 ? reach * 1.15 : 1.0;
  const double plot_x0 = x0, plot_x1 = x1 - kValueColumnPx;
  const auto x_of = [&](double v) { return plot_x0 + (plot_x1 - plot_x0) * (0.5 + 0.5 * v / reach); };
  cairo_t* cr = chart.cr();
  set_rgb(cr, 0x333333);
  cairo_set_line_width(cr, 1.2);
  cairo_move_to(cr, x_of(0), y0);
  cairo_line_to(cr, x_of(0), y1);
  cairo_stroke(cr);
  for (const double v : {-reach / 1.15, reach / 1.15}) {
    chart.text(x_of(v), y1 + 14, signed_fixed(v, digits), Chart::kCenter, 12, false, 0x555555);
  }
  chart.text(x_of(0), y1 + 14, "0", Chart::kCenter, 12, false, 0x555555);
  chart.text((plot_x0 + plot_x1) / 2, y1 + 36, axis, Chart::kCenter, 14, true);
  const double row_h = (y1 - y0) / std::max<std::size_t>(1, rows.size());
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const auto& r = rows[i];
    const double y = y0 + row_h * (i + 0.5);
    set_rgb(cr, 0xeeeeee);
    cairo_move_to(cr, plot_x0, y);
    cairo_line_to(cr, plot_x1, y);
    cairo_stroke(cr);
    set_rgb(cr, r.rgb);
    cairo_set_line_width(cr, 3);
    cairo_move_to(cr, x_of(scale * r.diff.lo), y);
    cairo_line_to(cr, x_of(scale * r.diff.hi), y);
    cairo_stroke(cr);
    cairo_set_line_width(cr, 1.2);
    cairo_new_path(cr);
    cairo_arc(cr, x_of(scale * r.diff.estimate), y, 6, 0, 2 * M_PI);
    cairo_fill(cr);
    chart.text(plot_x1 + 10, y,
               signed_fixed(scale * r.diff.estimate, digits) + " [" + signed_fixed(scale * r.diff.lo, digits) + ", " +
                   signed_fixed(scale * r.diff.hi, digits) + "]",
               Chart::kLeft, 12);
  }
}

}  // namespace

std::string render_paired_difference_png(const Report& report, const PlotOptions& options) {
  return render_paired_difference(report, options).png;
}

RenderedPlot render_paired_difference(const Report& report, const PlotOptions& options) {
  std::string why;
  if (!options.is_valid(&why)) throw Error("plot options: " + why);
  const std::string& ref = report.options.reference;
  std::vector<Row> sr, spl;
  for (const auto& p : report.paired) {
    std::size_t k = 0;
    while (k < report.summaries.size() && report.summaries[k].planner != p.planner) ++k;
    const std::uint32_t rgb = planner_rgb(k, p.planner);
    sr.push_back({p.planner, rgb, p.sr_diff, p.pairs});
    spl.push_back({p.planner, rgb, p.spl_diff, p.pairs});
  }
  const int height = std::max(options.height_px / 2, 170 + 44 * static_cast<int>(sr.size()));
  Chart chart(options.width_px, height, options.font_px);
  chart.title("Paired difference: " + ref + " minus each planner, same episodes",
              "> 0: " + ref + " better; whisker: " + fixed(100.0 * report.options.bootstrap.confidence, 0) +
                  " % paired bootstrap CI; clear of 0 = beyond episode noise; oracle = upper bound");
  const double top = kTitleBandPx + 16, bottom = height - 56.0;
  const double row_h = (bottom - top) / std::max<std::size_t>(1, sr.size());
  // The name column is as wide as the widest name, at most kMaxNameColumn of the image; names
  // that would not fit are drawn smaller, never into the panels.
  std::vector<std::string> names;
  double widest = 0;
  for (const auto& r : sr) {
    names.push_back(r.planner + " (" + std::to_string(r.pairs) + " pairs)");
    widest = std::max(widest, chart.text_width(names.back(), kNameSize) * 1.1);  // bold is ~10 % wider
  }
  const double column = std::min(widest, kMaxNameColumn * options.width_px);
  const double size = std::max(6.0, kNameSize * std::min(1.0, column / std::max(1.0, widest)));
  for (std::size_t i = 0; i < sr.size(); ++i) {
    chart.text(12, top + row_h * (i + 0.5), names[i], Chart::kLeft, size, true, sr[i].rgb);
  }
  const double panels = column + 32, split = panels + (options.width_px - panels) / 2.0;
  diff_panel(chart, panels, split, top, bottom, sr, 100.0, "\u0394SR (percentage points)", 1);
  diff_panel(chart, split + 20, options.width_px - 10.0, top, bottom, spl, 1.0, "\u0394SPL", 3);
  RenderedPlot out;
  out.width = options.width_px;
  out.height = height;
  out.png = chart.png();
  out.texts = chart.texts();
  return out;
}

}  // namespace ssr::eval
