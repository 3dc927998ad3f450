// SPDX-License-Identifier: Apache-2.0
#pragma once
// Private to plots*.cpp: a cairo image with plot panels, text, bars, error bars and legends.
#include <cairo.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

#include "ssr/core/error.hpp"
#include "ssr/eval/bounds.hpp"
#include "ssr/eval/plots.hpp"
#include "ssr/sim/palette.hpp"

namespace ssr::eval::plot_detail {

inline constexpr double kMarginPx = 70;       // left/bottom room for tick labels and axis titles
inline constexpr double kTitleBandPx = 56;
inline constexpr double kLegendBandPx = 28;  // a row of swatches under the title
inline constexpr double kSwatchPx = 14;
inline constexpr double kLegendGapPx = 18;
inline constexpr int kYTicks = 5;
inline constexpr double kBarFill = 0.8;       // fraction of a group's width taken by its bars
inline constexpr double kErrorCapPx = 5;

/// A planner's colour: the k-th of the palette, or the oracle's grey for a bound.
inline std::uint32_t planner_rgb(std::size_t k, const std::string& planner) {
  return is_bound(planner) ? sim::kOracleColor : sim::planner_color(k);
}

inline void set_rgb(cairo_t* cr, std::uint32_t rgb, double alpha = 1.0) {
  cairo_set_source_rgba(cr, ((rgb >> 16) & 0xff) / 255.0, ((rgb >> 8) & 0xff) / 255.0, (rgb & 0xff) / 255.0, alpha);
}

inline std::string fixed(double v, int digits) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

// One image with one or more plot panels; y axis from 0 to y_max.
class Chart {
 public:
  Chart(int width, int height, double font_px) : font_(font_px) {
    surface_ = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, width, height);
    cr_ = cairo_create(surface_);
    set_rgb(cr_, 0xffffff);
    cairo_paint(cr_);
  }
  ~Chart() {
    cairo_destroy(cr_);
    cairo_surface_destroy(surface_);
  }
  Chart(const Chart&) = delete;
  Chart& operator=(const Chart&) = delete;
  cairo_t* cr() { return cr_; }

  enum Anchor { kLeft, kCenter, kRight };
  void text(double x, double y, const std::string& s, Anchor anchor, double size, bool bold = false,
            std::uint32_t rgb = 0x222222, bool vertical = false) {
    cairo_save(cr_);
    cairo_select_font_face(cr_, "sans-serif", CAIRO_FONT_SLANT_NORMAL,
                           bold ? CAIRO_FONT_WEIGHT_BOLD : CAIRO_FONT_WEIGHT_NORMAL);
    cairo_set_font_size(cr_, size);
    cairo_text_extents_t e;
    cairo_text_extents(cr_, s.c_str(), &e);
    cairo_translate(cr_, x, y);
    if (vertical) cairo_rotate(cr_, -M_PI / 2);
    const double dx = anchor == kLeft ? 0 : anchor == kCenter ? -e.width / 2 - e.x_bearing : -e.width - e.x_bearing;
    cairo_move_to(cr_, dx, size * 0.35);
    set_rgb(cr_, rgb);
    cairo_show_text(cr_, s.c_str());
    cairo_restore(cr_);
    // The ink box in image coordinates (what layout tests check for overlap and clipping).
    const double bx0 = dx + e.x_bearing, bx1 = bx0 + e.width, by0 = size * 0.35 + e.y_bearing, by1 = by0 + e.height;
    if (!s.empty()) {
      texts_.push_back(vertical ? TextBox{s, x + by0, y - bx1, x + by1, y - bx0} : TextBox{s, x + bx0, y + by0, x + bx1, y + by1});
    }
  }
  const std::vector<TextBox>& texts() const { return texts_; }

  void title(const std::string& t, const std::string& subtitle) {
    const double w = cairo_image_surface_get_width(surface_);
    text(w / 2, 20, t, kCenter, font_ * 1.3, true);
    if (!subtitle.empty()) text(w / 2, 42, subtitle, kCenter, font_ * 0.85, false, 0x555555);
  }

  // Axes, horizontal grid lines and y tick labels of a panel [x0, x1] x [y0 (top), y1 (bottom)].
  struct Panel {
    double x0, x1, y0, y1, y_max;
    double y_px(double v) const { return y1 - (y1 - y0) * std::clamp(v / y_max, 0.0, 1.05); }
  };
  void axes(const Panel& p, const std::string& y_label, const std::string& x_label, int tick_digits) {
    cairo_set_line_width(cr_, 1.0);
    for (int i = 0; i <= kYTicks; ++i) {
      const double v = p.y_max * i / kYTicks;
      const double y = p.y_px(v);
      set_rgb(cr_, 0xdddddd);
      cairo_move_to(cr_, p.x0, y);
      cairo_line_to(cr_, p.x1, y);
      cairo_stroke(cr_);
      text(p.x0 - 8, y, fixed(v, tick_digits), kRight, font_ * 0.85);
    }
    set_rgb(cr_, 0x333333);
    cairo_set_line_width(cr_, 1.5);
    cairo_move_to(cr_, p.x0, p.y0);
    cairo_line_to(cr_, p.x0, p.y1);
    cairo_line_to(cr_, p.x1, p.y1);
    cairo_stroke(cr_);
    text(p.x0 - kMarginPx + 14, (p.y0 + p.y1) / 2, y_label, kCenter, font_, true, 0x222222, true);
    if (!x_label.empty()) text((p.x0 + p.x1) / 2, p.y1 + 44, x_label, kCenter, font_, true);
  }

  void rect(double x0, double y0, double x1, double y1, std::uint32_t rgb) {
    set_rgb(cr_, rgb);
    cairo_rectangle(cr_, x0, std::min(y0, y1), x1 - x0, std::abs(y1 - y0));
    cairo_fill(cr_);
  }

  /// The k-th planner's bar or swatch: filled in its colour, or hatched for a bound.
  void planner_rect(double x0, double y0, double x1, double y1, std::size_t k, const std::string& planner) {
    const std::uint32_t rgb = planner_rgb(k, planner);
    if (is_bound(planner))
      hatched_rect(x0, y0, x1, y1, rgb);
    else
      rect(x0, y0, x1, y1, rgb);
  }

  void error_bar(double x, double y_lo, double y_hi, std::uint32_t rgb = 0x111111) {
    set_rgb(cr_, rgb);
    cairo_set_line_width(cr_, 1.6);
    cairo_move_to(cr_, x, y_lo);
    cairo_line_to(cr_, x, y_hi);
    for (double y : {y_lo, y_hi}) {
      cairo_move_to(cr_, x - kErrorCapPx, y);
      cairo_line_to(cr_, x + kErrorCapPx, y);
    }
    cairo_stroke(cr_);
  }

  // One row of colour swatches with names, centred at y (between the subtitle and the panel);
  // a bound's swatch is hatched and named as the bound it is.
  void legend(double y, const std::vector<std::string>& names) {
    const double size = font_ * 0.9;
    std::vector<std::string> shown;
    for (const auto& n : names) shown.push_back(bound_label(n));
    double width = 0;
    for (const auto& n : shown) width += kSwatchPx + 6 + text_width(n, size) + kLegendGapPx;
    double x = (cairo_image_surface_get_width(surface_) - width) / 2;
    for (std::size_t k = 0; k < names.size(); ++k) {
      planner_rect(x, y - kSwatchPx / 2, x + kSwatchPx, y + kSwatchPx / 2, k, names[k]);
      text(x + kSwatchPx + 6, y, shown[k], kLeft, size);
      x += kSwatchPx + 6 + text_width(shown[k], size) + kLegendGapPx;
    }
  }

  // A reference bar: light fill, diagonal hatching, outline (the oracle's upper bound).
  void hatched_rect(double x0, double y0, double x1, double y1, std::uint32_t rgb) {
    const double top = std::min(y0, y1), bottom = std::max(y0, y1);
    if (bottom - top < 0.5 || x1 - x0 < 0.5) return;
    cairo_save(cr_);
    cairo_rectangle(cr_, x0, top, x1 - x0, bottom - top);
    set_rgb(cr_, rgb, 0.25);
    cairo_fill_preserve(cr_);
    cairo_clip_preserve(cr_);
    set_rgb(cr_, rgb);
    cairo_set_line_width(cr_, 1.5);
    cairo_stroke(cr_);
    for (double d = -(bottom - top); d < x1 - x0; d += 7) {
      cairo_move_to(cr_, x0 + d, bottom);
      cairo_line_to(cr_, x0 + d + (bottom - top), top);
    }
    cairo_set_line_width(cr_, 1.2);
    cairo_stroke(cr_);
    cairo_restore(cr_);
  }

  void dashed_line(double x0, double y0, double x1, double y1, std::uint32_t rgb, double width = 2.0) {
    const double dash[] = {6, 4};
    cairo_save(cr_);
    cairo_set_dash(cr_, dash, 2, 0);
    set_rgb(cr_, rgb);
    cairo_set_line_width(cr_, width);
    cairo_move_to(cr_, x0, y0);
    cairo_line_to(cr_, x1, y1);
    cairo_stroke(cr_);
    cairo_restore(cr_);
  }

  double text_width(const std::string& s, double size) {
    cairo_save(cr_);
    cairo_select_font_face(cr_, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
    cairo_set_font_size(cr_, size);
    cairo_text_extents_t e;
    cairo_text_extents(cr_, s.c_str(), &e);
    cairo_restore(cr_);
    return e.x_advance;
  }

  std::string png() {
    std::string out;
    cairo_surface_flush(surface_);
    auto writer = [](void* closure, const unsigned char* data, unsigned int length) {
      static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
      return CAIRO_STATUS_SUCCESS;
    };
    if (cairo_surface_write_to_png_stream(surface_, writer, &out) != CAIRO_STATUS_SUCCESS) {
      throw Error("plots: PNG encoding failed");
    }
    return out;
  }

 private:
  double font_;
  std::vector<TextBox> texts_;
  cairo_surface_t* surface_ = nullptr;
  cairo_t* cr_ = nullptr;
};

}  // namespace ssr::eval::plot_detail
