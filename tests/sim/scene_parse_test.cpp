// SPDX-License-Identifier: Apache-2.0
// Every malformed-scene case of issue 2: each row mutates the valid two_rooms fixture and names
// the exact error message parse_scene must give.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <functional>
#include <string>

#include "fixture_paths.hpp"
#include "ssr/core/error.hpp"
#include "ssr/core/file_io.hpp"
#include "ssr/sim/scene.hpp"
#include "support/test_support.hpp"

namespace ssr::sim {
namespace {

using nlohmann::json;

using test::kFixtures;

json two_rooms() { return json::parse(read_file(kFixtures + "two_rooms.json")); }

std::string error_of(const std::string& text) {
  try {
    parse_scene(text, "house.json");
  } catch (const Error& e) {
    return e.what();
  }
  return "(no error)";
}

struct MalformedCase {
  const char* name;
  std::function<void(json&)> mutate;
  const char* message;  // expected ssr::Error text, source "house.json"
};

class MalformedScene : public testing::TestWithParam<MalformedCase> {};

TEST_P(MalformedScene, GivesExactError) {
  json doc = two_rooms();
  GetParam().mutate(doc);
  EXPECT_EQ(error_of(doc.dump()), GetParam().message);
}

const MalformedCase kCases[] = {
    // Format tag and top-level fields.
    {"format_missing", [](json& d) { d.erase("format"); },
     "house.json: format: required field is missing"},
    {"format_wrong", [](json& d) { d["format"] = "ssr-scene/2"; },
     "house.json: format: must be \"ssr-scene/1\", got \"ssr-scene/2\""},
    {"format_not_string", [](json& d) { d["format"] = 1; },
     "house.json: format: must be \"ssr-scene/1\", got 1"},
    {"name_missing", [](json& d) { d.erase("name"); },
     "house.json: name: required field is missing"},
    {"name_empty", [](json& d) { d["name"] = ""; }, "house.json: name: must not be empty"},
    {"wall_height_zero", [](json& d) { d["wall_height"] = 0; },
     "house.json: wall_height: must be > 0, got 0"},
    {"wall_height_string", [](json& d) { d["wall_height"] = "2.6"; },
     "house.json: wall_height: must be a number, got \"2.6\""},
    {"wall_height_huge", [](json& d) { d["wall_height"] = 1e300; },
     "house.json: wall_height: must be within +-100000, got 1e+300"},
    {"rooms_missing", [](json& d) { d.erase("rooms"); },
     "house.json: rooms: required field is missing"},
    {"rooms_not_array", [](json& d) { d["rooms"] = json::object(); },
     "house.json: rooms: must be an array, got {}"},
    {"objects_missing", [](json& d) { d.erase("objects"); },
     "house.json: objects: required field is missing"},
    // Empty scene.
    {"no_rooms",
     [](json& d) {
       d["rooms"] = json::array();
       d["objects"] = json::array();
       d["doors"] = json::array();
     },
     "house.json: rooms: must not be empty (a scene needs at least one room)"},
    {"no_walls", [](json& d) { d["walls"] = json::array(); },
     "house.json: walls: must not be empty (a scene needs at least one wall)"},
    // Rooms.
    {"room_not_object", [](json& d) { d["rooms"][1] = 3; },
     "house.json: rooms[1]: must be an object, got 3"},
    {"room_id_missing", [](json& d) { d["rooms"][1].erase("id"); },
     "house.json: rooms[1].id: required field is missing"},
    {"room_duplicate_id", [](json& d) { d["rooms"][1]["id"] = "r0"; },
     "house.json: rooms[1].id: duplicate id \"r0\" (also rooms[0])"},
    {"room_type_not_snake", [](json& d) { d["rooms"][0]["type"] = "Living Room"; },
     "house.json: rooms[0].type: must be lower_snake_case (e.g. \"living_room\"), got \"Living "
     "Room\""},
    {"room_type_double_underscore", [](json& d) { d["rooms"][0]["type"] = "living__room"; },
     "house.json: rooms[0].type: must be lower_snake_case (e.g. \"living_room\"), got "
     "\"living__room\""},
    {"polygon_two_vertices",
     [](json& d) { d["rooms"][0]["polygon"] = json::parse("[[0,0],[4,0]]"); },
     "house.json: rooms[0].polygon: must have at least 3 vertices, got 2"},
    {"polygon_vertex_3d", [](json& d) { d["rooms"][0]["polygon"][2] = json::parse("[4,3,0]"); },
     "house.json: rooms[0].polygon[2]: must have 2 numbers [x, y], got 3"},
    {"polygon_vertex_1d", [](json& d) { d["rooms"][0]["polygon"][2] = json::parse("[4]"); },
     "house.json: rooms[0].polygon[2]: must have 2 numbers [x, y], got 1"},
    {"polygon_vertex_nan_string", [](json& d) { d["rooms"][0]["polygon"][2][1] = "NaN"; },
     "house.json: rooms[0].polygon[2][1]: must be a number, got \"NaN\""},
    {"polygon_vertex_null", [](json& d) { d["rooms"][0]["polygon"][2][0] = nullptr; },
     "house.json: rooms[0].polygon[2][0]: must be a number, got null"},
    {"polygon_bowtie",
     [](json& d) { d["rooms"][0]["polygon"] = json::parse("[[0,0],[4,3],[4,0],[0,3]]"); },
     "house.json: rooms[0].polygon: self-intersecting: edge 0 [0, 0]-[4, 3] meets edge 2 [4, "
     "0]-[0, 3]"},
    {"polygon_collinear",
     [](json& d) { d["rooms"][0]["polygon"] = json::parse("[[0,0],[2,0],[4,0]]"); },
     "house.json: rooms[0].polygon: zero area (0 m^2)"},
    {"polygon_spike",
     [](json& d) {
       d["rooms"][0]["polygon"] = json::parse("[[0,0],[4,0],[4,3],[4,5],[4,4],[0,3]]");
     },
     "house.json: rooms[0].polygon: self-intersecting: edge 2 [4, 3]-[4, 5] meets edge 4 [4, "
     "4]-[0, 3]"},
    {"polygon_repeated_vertex",
     [](json& d) { d["rooms"][0]["polygon"] = json::parse("[[0,0],[4,0],[4,0],[4,3]]"); },
     "house.json: rooms[0].polygon[2]: repeats the previous vertex [4, 0]"},
    {"polygon_closed_explicitly",
     [](json& d) { d["rooms"][0]["polygon"].push_back(json::parse("[0,0]")); },
     "house.json: rooms[0].polygon[4]: repeats the first vertex (polygons close implicitly; do not "
     "repeat it)"},
    // Walls.
    {"wall_negative_thickness", [](json& d) { d["walls"][2]["thickness"] = -0.1; },
     "house.json: walls[2].thickness: must be > 0, got -0.1"},
    {"wall_zero_thickness", [](json& d) { d["walls"][2]["thickness"] = 0; },
     "house.json: walls[2].thickness: must be > 0, got 0"},
    {"wall_thickness_missing", [](json& d) { d["walls"][2].erase("thickness"); },
     "house.json: walls[2].thickness: required field is missing"},
    {"wall_point_3d", [](json& d) { d["walls"][0]["b"] = json::parse("[4,0,0]"); },
     "house.json: walls[0].b: must have 2 numbers [x, y], got 3"},
    {"wall_point_not_array", [](json& d) { d["walls"][0]["a"] = "0,0"; },
     "house.json: walls[0].a: must be an array [x, y], got \"0,0\""},
    {"wall_zero_length", [](json& d) { d["walls"][0]["b"] = json::parse("[-0.06,0]"); },
     "house.json: walls[0].b: zero-length wall: b equals a [-0.06, 0]"},
    // Doors.
    {"door_unknown_room", [](json& d) { d["doors"][0]["rooms"][1] = "r9"; },
     "house.json: doors[0].rooms[1]: unknown room \"r9\""},
    {"door_no_rooms", [](json& d) { d["doors"][0]["rooms"] = json::array(); },
     "house.json: doors[0].rooms: must list at least one room"},
    {"door_room_twice", [](json& d) { d["doors"][0]["rooms"][1] = "r0"; },
     "house.json: doors[0].rooms[1]: room \"r0\" listed twice"},
    {"door_room_not_string", [](json& d) { d["doors"][0]["rooms"][0] = 0; },
     "house.json: doors[0].rooms[0]: must be a string, got 0"},
    // Objects.
    {"object_negative_size", [](json& d) { d["objects"][3]["size"][1] = -0.2; },
     "house.json: objects[3].size[1]: must be > 0, got -0.2"},
    {"object_zero_size", [](json& d) { d["objects"][0]["size"][2] = 0; },
     "house.json: objects[0].size[2]: must be > 0, got 0"},
    {"object_size_2d", [](json& d) { d["objects"][0]["size"] = json::parse("[0.5,0.5]"); },
     "house.json: objects[0].size: must have 3 numbers [x, y, z], got 2"},
    {"object_center_overflow", [](json& d) { d["objects"][1]["center"][0] = "1e400"; },
     "house.json: objects[1].center[0]: must be a number, got \"1e400\""},
    {"object_yaw_bool", [](json& d) { d["objects"][1]["yaw"] = true; },
     "house.json: objects[1].yaw: must be a number, got true"},
    {"object_unknown_room", [](json& d) { d["objects"][2]["room"] = "garage"; },
     "house.json: objects[2].room: unknown room \"garage\""},
    {"object_duplicate_id", [](json& d) { d["objects"][4]["id"] = "o1"; },
     "house.json: objects[4].id: duplicate id \"o1\" (also objects[1])"},
    {"object_empty_id", [](json& d) { d["objects"][4]["id"] = ""; },
     "house.json: objects[4].id: must not be empty"},
    {"object_category_camel", [](json& d) { d["objects"][3]["category"] = "tvMonitor"; },
     "house.json: objects[3].category: must be lower_snake_case (e.g. \"tv_monitor\"), got "
     "\"tvMonitor\""},
    {"object_category_trailing_underscore", [](json& d) { d["objects"][3]["category"] = "tv_"; },
     "house.json: objects[3].category: must be lower_snake_case (e.g. \"tv_monitor\"), got "
     "\"tv_\""},
    {"object_below_floor", [](json& d) { d["objects"][0]["center"][2] = 0.5; },
     "house.json: objects[0].center[2]: box bottom (center z - size z / 2) is below the floor: "
     "-0.4"},
    {"object_not_object", [](json& d) { d["objects"][0] = json::array(); },
     "house.json: objects[0]: must be an object, got []"},
};

INSTANTIATE_TEST_SUITE_P(Scene, MalformedScene, testing::ValuesIn(kCases),
                         [](const testing::TestParamInfo<MalformedCase>& info) {
                           return info.param.name;
                         });

TEST(SceneParse, RejectsTextThatIsNotJson) {
  EXPECT_EQ(error_of(""),
            "house.json: not valid JSON: parse error at line 1, column 1: syntax error while "
            "parsing value - unexpected end of input; expected '[', '{', or a literal");
  EXPECT_EQ(error_of("{\"format\": NaN}")
                .rfind("house.json: not valid JSON: parse error at line 1, column 12", 0),
            0u);
  EXPECT_EQ(error_of("[1, 2]"), "house.json: top level: must be a JSON object, got [1,2]");
}

TEST(SceneParse, DeepNestingIsAnErrorNotACrash) {
  // 100000 levels overflowed the stack (exit 139) in the recursive dump used to quote the value.
  EXPECT_EQ(error_of(std::string(100000, '[') + std::string(100000, ']')),
            "house.json: byte 64: nested deeper than 64 levels");
  std::string text = two_rooms().dump();
  const std::string needle = "\"wall_height\":2.6";
  text.replace(text.find(needle), needle.size(), "\"wall_height\":" + std::string(5000, '{'));
  EXPECT_NE(error_of(text).find("nested deeper than 64 levels"), std::string::npos);
  // Within the limit, a nested value is named by its size, never serialised.
  EXPECT_EQ(error_of("[" + std::string(50, '[') + std::string(50, ']') + ", 1]"),
            "house.json: top level: must be a JSON object, got an array of 2 items");
}

TEST(SceneParse, RejectsOverflowingNumberLiteral) {
  // 1e400 is valid JSON grammar but no double holds it; the JSON reader refuses it.
  std::string text = two_rooms().dump();
  const std::string needle = "\"wall_height\":2.6";
  text.replace(text.find(needle), needle.size(), "\"wall_height\":1e400");
  EXPECT_EQ(error_of(text), "house.json: not valid JSON: number overflow parsing '1e400'");
}

TEST(SceneParse, IgnoresExtraFields) {
  json doc = two_rooms();
  doc["generator"] = {{"seed", 7}};
  doc["rooms"][0]["floor_material"] = "tiles";
  doc["objects"][0]["color"] = "white";
  const Scene scene = parse_scene(doc.dump(), "house.json");
  EXPECT_EQ(scene.rooms.size(), 2u);
  EXPECT_EQ(scene.objects[0].category, "refrigerator");
}

TEST(SceneParse, ReadsEveryField) {
  const Scene s = load_scene(kFixtures + "two_rooms.json");
  EXPECT_EQ(s.name, "two-rooms");
  EXPECT_DOUBLE_EQ(s.wall_height, 2.6);
  ASSERT_EQ(s.rooms.size(), 2u);
  EXPECT_EQ(s.rooms[1].id, "r1");
  EXPECT_EQ(s.rooms[1].type, "living_room");
  ASSERT_EQ(s.rooms[1].polygon.size(), 4u);
  EXPECT_EQ(s.rooms[1].polygon[2], (Vec2{4, 7}));
  ASSERT_EQ(s.walls.size(), 6u);
  EXPECT_EQ(s.walls[5].a, (Vec2{2.1, 3}));
  EXPECT_DOUBLE_EQ(s.walls[5].thickness, 0.12);
  ASSERT_EQ(s.doors.size(), 1u);
  EXPECT_EQ(s.doors[0].rooms, (std::vector<std::string>{"r0", "r1"}));
  ASSERT_EQ(s.objects.size(), 5u);
  EXPECT_EQ(s.objects[1].id, "o1");
  EXPECT_EQ(s.objects[1].center, (Vec3{1, 1.5, 0.45}));
  EXPECT_EQ(s.objects[1].size, (Vec3{0.5, 0.5, 0.9}));
  EXPECT_DOUBLE_EQ(s.objects[1].yaw, 0.5);
  EXPECT_EQ(s.objects[1].room, "r0");
}

TEST(SceneParse, LoadSceneNamesThePathInErrors) {
  const auto path = test_support::scratch_dir("scene_parse_path") / "bad.json";
  write_file_atomic(path, "{\"format\": \"ssr-scene/0\"}");
  try {
    load_scene(path);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()),
              path.string() + ": format: must be \"ssr-scene/1\", got \"ssr-scene/0\"");
  }
  std::filesystem::remove(path);
  EXPECT_THROW(load_scene(path), Error);  // missing file
}

}  // namespace
}  // namespace ssr::sim
