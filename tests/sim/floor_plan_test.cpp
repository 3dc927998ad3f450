// SPDX-License-Identifier: Apache-2.0
// FloorPlanCanvas: transform, drawing where the geometry says, PNG output read back with cairo.
#include "ssr/sim/floor_plan.hpp"

#include <cairo.h>
#include <gtest/gtest.h>

#include <cmath>

#include "fixture_paths.hpp"
#include "ssr/core/error.hpp"
#include "ssr/sim/scene_geometry.hpp"
#include "support/test_support.hpp"

namespace ssr::sim {
namespace {

using test::kFixtures;

bool is_dark(const Rgba& c) { return c.r < 0.3 && c.g < 0.3 && c.b < 0.3 && c.a > 0.99; }
bool near(const Rgba& a, const Rgba& b, double tol = 2.5 / 255) {
  return std::abs(a.r - b.r) <= tol && std::abs(a.g - b.g) <= tol && std::abs(a.b - b.b) <= tol &&
         std::abs(a.a - b.a) <= tol;
}
Rgba at(const FloorPlanCanvas& c, const Vec2& world) {
  const Vec2 p = c.to_pixel(world);
  return c.pixel(static_cast<int>(std::floor(p.x)), static_cast<int>(std::floor(p.y)));
}

TEST(FloorPlanCanvas, TransformFitsWidthAndInvertsExactly) {
  FloorPlanStyle style;
  style.width_px = 600;
  const FloorPlanCanvas canvas(Box2{{-1, -1}, {4, 1}}, style);  // 5 m x 2 m
  const double expected_scale = (600 - 2 * style.margin_px) / 5.0;
  EXPECT_DOUBLE_EQ(canvas.pixels_per_metre(), expected_scale);
  EXPECT_EQ(canvas.width(), 600);
  EXPECT_EQ(canvas.height(),
            static_cast<int>(std::ceil(2 * expected_scale + 2 * style.margin_px +
                                       style.title_band_px + style.footer_band_px)));
  const Vec2 top_left = canvas.to_pixel({-1, 1});
  EXPECT_DOUBLE_EQ(top_left.x, style.margin_px);
  EXPECT_DOUBLE_EQ(top_left.y, style.margin_px + style.title_band_px);
  const Vec2 p = canvas.to_pixel({2.5, -0.25});
  EXPECT_GT(p.y, top_left.y);  // world y up is pixel y down
  const Vec2 back = canvas.to_world(p);
  EXPECT_NEAR(back.x, 2.5, 1e-12);
  EXPECT_NEAR(back.y, -0.25, 1e-12);
}

TEST(FloorPlanCanvas, TallScenesAreScaledToTheMaximumHeight) {
  FloorPlanStyle style;
  style.width_px = 500;
  style.max_height_px = 800;
  const FloorPlanCanvas canvas(Box2{{0, 0}, {1, 20}}, style);
  EXPECT_LE(canvas.height(), 800);
  EXPECT_NEAR(canvas.to_pixel({0.5, 0}).x, 250, 1e-9);  // plan centred horizontally
}

TEST(FloorPlanCanvas, RejectsInvalidStyleAndEmptyWorld) {
  FloorPlanStyle style;
  style.width_px = 10;
  std::string why;
  EXPECT_FALSE(style.is_valid(&why));
  EXPECT_NE(why.find("width_px"), std::string::npos);
  EXPECT_THROW(FloorPlanCanvas(Box2{{0, 0}, {1, 1}}, style), Error);
  EXPECT_TRUE(FloorPlanStyle{}.is_valid(nullptr));
  EXPECT_THROW(FloorPlanCanvas(Box2{{0, 0}, {0, 1}}), Error);
  EXPECT_THROW(FloorPlanCanvas(Box2{{0, 0}, {NAN, 1}}), Error);
}

TEST(FloorPlanCanvas, DrawsWallsRoomsObjectsAndDoorGapsWhereTheSceneSays) {
  const Scene scene = load_scene(kFixtures + "two_rooms.json");
  FloorPlanStyle style;
  style.width_px = 800;
  FloorPlanCanvas canvas(scene_bounds(scene), style);
  canvas.draw_scene(scene);
  // Walls: outline and the interior wall either side of the doorway.
  EXPECT_TRUE(is_dark(at(canvas, {2.0, 0.0})));
  EXPECT_TRUE(is_dark(at(canvas, {4.0, 5.0})));
  EXPECT_TRUE(is_dark(at(canvas, {0.6, 3.0})));
  EXPECT_TRUE(is_dark(at(canvas, {3.0, 3.0})));
  // The doorway (x 1.2..2.1 on y = 3) is a gap: no wall drawn there.
  EXPECT_FALSE(is_dark(at(canvas, {1.9, 3.0})));
  // Room tints away from objects and labels.
  EXPECT_TRUE(near(at(canvas, {3.0, 2.0}), room_color("kitchen")));
  EXPECT_TRUE(near(at(canvas, {3.0, 4.0}), room_color("living_room")));
  // The sofa's corner area is drawn in its category colour blended over the room tint.
  const Rgba sofa = category_color("sofa");
  const Rgba room = room_color("living_room");
  const Rgba blended{sofa.a * sofa.r + (1 - sofa.a) * room.r,
                     sofa.a * sofa.g + (1 - sofa.a) * room.g,
                     sofa.a * sofa.b + (1 - sofa.a) * room.b, 1.0};
  EXPECT_TRUE(near(at(canvas, {1.2, 6.1}), blended, 3.0 / 255));
  // Outside the building: white background.
  EXPECT_TRUE(near(canvas.pixel(2, 2), Rgba{1, 1, 1, 1}));
}

TEST(FloorPlanCanvas, PngHasTheCanvasSizeAndPixels) {
  const Scene scene = load_scene(kFixtures + "single_room_chair.json");
  FloorPlanStyle style;
  style.width_px = 420;
  const auto path = test_support::scratch_dir("floor_plan_png") / "floor_plan.png";
  render_scene_png(scene, path, style);
  cairo_surface_t* png = cairo_image_surface_create_from_png(path.c_str());
  ASSERT_EQ(cairo_surface_status(png), CAIRO_STATUS_SUCCESS);
  FloorPlanCanvas expected(scene_bounds(scene), style);
  expected.draw_scene(scene);
  EXPECT_EQ(cairo_image_surface_get_width(png), expected.width());
  EXPECT_EQ(cairo_image_surface_get_height(png), expected.height());
  // Count dark pixels along the bottom wall's centre line in the decoded file.
  const Vec2 left = expected.to_pixel({0.2, 0.0});
  const Vec2 right = expected.to_pixel({2.8, 0.0});
  const int row = static_cast<int>(left.y);
  const unsigned char* data =
      cairo_image_surface_get_data(png) + row * cairo_image_surface_get_stride(png);
  int dark = 0, total = 0;
  for (int x = static_cast<int>(left.x); x <= static_cast<int>(right.x); ++x, ++total) {
    const std::uint32_t argb = reinterpret_cast<const std::uint32_t*>(data)[x];
    if (((argb >> 16) & 0xff) < 80 && ((argb >> 8) & 0xff) < 80 && (argb & 0xff) < 80) ++dark;
  }
  EXPECT_EQ(dark, total);
  cairo_surface_destroy(png);
  std::filesystem::remove(path);
}

TEST(FloorPlanCanvas, LabelsAvoidEachOther) {
  FloorPlanCanvas canvas(Box2{{0, 0}, {10, 10}});
  EXPECT_TRUE(canvas.draw_label({5, 5}, "chair", {0, 0, 0, 1}, 12));
  EXPECT_FALSE(canvas.draw_label({5.05, 5}, "table", {0, 0, 0, 1}, 12));  // overlaps
  EXPECT_TRUE(canvas.draw_label({5, 3}, "table", {0, 0, 0, 1}, 12));
  EXPECT_FALSE(canvas.draw_label({-3, 5}, "outside", {0, 0, 0, 1}, 12));  // off the image
  EXPECT_GT(canvas.text_width_px("refrigerator", 12), canvas.text_width_px("tv", 12));
}

TEST(FloorPlanCanvas, OverlayPrimitivesPaintTheirPixels) {
  FloorPlanCanvas canvas(Box2{{0, 0}, {10, 10}});
  const Rgba red{1, 0, 0, 1}, blue{0, 0, 1, 1}, green{0, 1, 0, 1};
  canvas.draw_cells({0, 0}, 1.0, 2, 1, {red, Rgba{0, 0, 0, 0}});
  EXPECT_TRUE(near(at(canvas, {0.5, 0.5}), red));
  EXPECT_TRUE(near(at(canvas, {1.5, 0.5}), Rgba{1, 1, 1, 1}));  // alpha-0 cell skipped
  EXPECT_THROW(canvas.draw_cells({0, 0}, 1.0, 2, 2, {red}), Error);
  canvas.draw_disc({5, 5}, 1.0, blue);
  EXPECT_TRUE(near(at(canvas, {5.5, 5.5}), blue));
  EXPECT_TRUE(near(at(canvas, {6.2, 6.2}), Rgba{1, 1, 1, 1}));  // outside the unit disc
  canvas.draw_box({8, 2}, {2, 0.5}, M_PI / 2, green, {0, 0, 0, 0});
  EXPECT_TRUE(near(at(canvas, {8, 2.8}), green));  // rotated: long side along y
  EXPECT_FALSE(near(at(canvas, {8.8, 2}), green));
  canvas.draw_path({{1, 8}, {9, 8}}, red, 4.0);
  EXPECT_TRUE(near(at(canvas, {5, 8}), red, 0.05));
  EXPECT_THROW(canvas.pixel(-1, 0), Error);
}

TEST(FloorPlanPalette, FixedColoursPerTypeAndStableHashes) {
  EXPECT_EQ(room_color("kitchen"), Rgba::hex(0xfde3bd));
  EXPECT_FALSE(room_color("kitchen") == room_color("bedroom"));
  EXPECT_EQ(room_color("wine_cellar"), room_color("wine_cellar"));  // unknown: hashed, stable
  EXPECT_EQ(category_color("chair"), category_color("chair"));
  EXPECT_EQ(display_name("tv_monitor"), "tv monitor");
}

}  // namespace
}  // namespace ssr::sim
