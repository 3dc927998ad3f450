// SPDX-License-Identifier: Apache-2.0
#include "ssr/reasoning/knowledge_base.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>

#include "ssr/core/error.hpp"
#include "support/test_support.hpp"

namespace ssr::reasoning {
namespace {

using ::testing::HasSubstr;

const char* kRooms = R"(
about: test rooms, written for this test
rooms:
  bedroom: sleeping
  kitchen: cooking
)";

std::string load_error(const std::string& objects_yaml) {
  try {
    KnowledgeBase::from_files({{"rooms.yaml", kRooms}, {"objects.yaml", objects_yaml}});
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST(KnowledgeBase, EmbeddedMeetsTheSizeRequirements) {
  const auto kb = KnowledgeBase::embedded();
  EXPECT_GE(kb->rooms().size(), 15u);
  EXPECT_GE(kb->categories().size(), 80u);
  for (const auto& c : kb->categories()) {
    double sum = 0;
    for (double p : c.room_probability) sum += p;
    EXPECT_NEAR(sum, 1.0, 1e-9) << c.name;
  }
}

TEST(KnowledgeBase, EmbeddedHasEveryBenchmarkGoalCategory) {
  const auto kb = KnowledgeBase::embedded();
  // HM3D ObjectNav goals and the MP3D ObjectNav categories (home objects).
  for (const char* goal : {"chair", "bed", "plant", "toilet", "tv_monitor", "sofa", "table", "picture", "cabinet",
                           "cushion", "chest_of_drawers", "sink", "stool", "towel", "shower", "bathtub", "counter",
                           "fireplace", "gym_equipment", "seating", "clothes", "fire_extinguisher", "desk", "keyboard",
                           "office_chair", "printer", "whiteboard"})
    EXPECT_TRUE(kb->category_index(goal).has_value()) << goal;
}

TEST(KnowledgeBase, ResolvesSynonymsPluralsAndSpellings) {
  const auto kb = KnowledgeBase::embedded();
  auto name = [&](const char* text) {
    const auto i = kb->resolve(text);
    return i ? kb->categories()[*i].name : std::string("<none>");
  };
  EXPECT_EQ(name("couch"), "sofa");
  EXPECT_EQ(name("Couches"), "sofa");
  EXPECT_EQ(name("TV"), "tv_monitor");
  EXPECT_EQ(name("television"), "tv_monitor");
  EXPECT_EQ(name("monitor"), "tv_monitor");
  EXPECT_EQ(name("screen"), "tv_monitor");
  EXPECT_EQ(name("potted_plant"), "plant");
  EXPECT_EQ(name("houseplants"), "plant");
  EXPECT_EQ(name("cacti"), "plant");
  EXPECT_EQ(name("fire extinguisher"), "fire_extinguisher");
  EXPECT_EQ(name("Fire-Extinguishers"), "fire_extinguisher");
  EXPECT_EQ(name("loo"), "toilet");
  EXPECT_EQ(name("restroom"), "toilet");
  EXPECT_EQ(name("shelves"), "shelf");
  EXPECT_EQ(name("knives"), "cutlery");
  EXPECT_EQ(name("mice"), "mouse");
  EXPECT_EQ(name("chest of drawers"), "chest_of_drawers");
  EXPECT_EQ(name("bookshelves"), "bookshelf");
  EXPECT_EQ(name("wall"), "<none>");
}

TEST(KnowledgeBase, MeaninglessLabelsIncludePluralsAndSnakeCase) {
  const auto kb = KnowledgeBase::embedded();
  for (const char* m : {"wall", "Walls", "floor", "ceiling", "object", "thing", "unknown", "misc", "background",
                        "door_frame", "door frame", "window"})
    EXPECT_TRUE(kb->is_meaningless(m)) << m;
  for (const char* m : {"chair", "picture frame", "sofa"}) EXPECT_FALSE(kb->is_meaningless(m)) << m;
}

TEST(KnowledgeBase, CouplingIsSymmetricAndZeroWhenUnlisted) {
  const auto kb = KnowledgeBase::embedded();
  const auto bed = *kb->category_index("bed"), pillow = *kb->category_index("pillow");
  const auto toilet = *kb->category_index("toilet"), stove = *kb->category_index("stove");
  const auto piano = *kb->category_index("piano");
  EXPECT_DOUBLE_EQ(kb->coupling(bed, pillow), 1.0);
  EXPECT_DOUBLE_EQ(kb->coupling(pillow, bed), 1.0);
  EXPECT_LT(kb->coupling(toilet, stove), 0.0);
  EXPECT_DOUBLE_EQ(kb->coupling(piano, toilet), 0.0);
}

TEST(KnowledgeBase, NormalisesDistributionsWithinTolerance) {
  const auto kb = KnowledgeBase::from_files(
      {{"rooms.yaml", kRooms},
       {"objects.yaml", "about: t\nobjects:\n  bed: {rooms: {bedroom: 0.99, kitchen: 0.03}}\n"}});
  EXPECT_NEAR(kb.categories()[0].room_probability[0], 0.99 / 1.02, 1e-12);
  EXPECT_NEAR(kb.categories()[0].room_probability[1], 0.03 / 1.02, 1e-12);
}

TEST(KnowledgeBase, RejectsBadFilesWithClearErrors) {
  EXPECT_THAT(load_error("about: t\nobjects:\n  bed: {rooms: {bedrom: 1.0}}\n"),
              HasSubstr("objects.yaml:3: objects.bed.rooms.bedrom: unknown room type (did you mean bedroom?)"));
  EXPECT_THAT(load_error("about: t\nobjects:\n  bed: {rooms: {bedroom: 0.5, kitchen: 0.2}}\n"),
              HasSubstr("objects.bed.rooms: probabilities sum to 0.700"));
  EXPECT_THAT(load_error("about: t\nobjects:\n  bed: {rooms: {bedroom: -0.5, kitchen: 1.5}}\n"),
              HasSubstr("probability must be in [0, 1]"));
  EXPECT_THAT(load_error("about: t\nobjects:\n  bed: {rooms: {bedroom: 1}, synonyms: [cot]}\n"
                         "  crib: {rooms: {bedroom: 1}, synonyms: [Cot]}\n"),
              HasSubstr("objects.crib.synonyms: \"Cot\" already names bed"));
  EXPECT_THAT(load_error("about: t\nobjects:\n  bed: {rooms: {bedroom: 1}}\n  bed: {rooms: {kitchen: 1}}\n"),
              HasSubstr("defined twice"));
  EXPECT_THAT(load_error("about: t\nobjects:\n  Bed: {rooms: {bedroom: 1}}\n"), HasSubstr("lower_snake_case"));
  EXPECT_THAT(load_error("about: t\nobjects:\n  bed: {rooms: {bedroom: 1}, synonym: [cot]}\n"),
              HasSubstr("unknown key `synonym` (did you mean synonyms?)"));
  EXPECT_THAT(load_error("about: t\nobjects:\n  bed: {synonyms: [cot]}\n"), HasSubstr("objects.bed.rooms: missing"));
  EXPECT_THAT(load_error("objects:\n  bed: {rooms: {bedroom: 1}}\n"), HasSubstr("missing `about:`"));
  EXPECT_THAT(load_error("about: t\nobject:\n  bed: {rooms: {bedroom: 1}}\n"),
              HasSubstr("unknown key `object` (did you mean objects?)"));
  EXPECT_THAT(load_error("about: t\nobjects:\n  bed: {rooms: {bedroom: 1}}\ncoupling:\n  - [bed, bead, 0.5]\n"),
              HasSubstr("coupling: unknown category \"bead\" (did you mean bed?)"));
  EXPECT_THAT(load_error("about: t\nobjects:\n  bed: {rooms: {bedroom: 1}}\n  pillow: {rooms: {bedroom: 1}}\n"
                         "coupling:\n  - [bed, pillow, 0.5]\n  - [pillow, bed, 0.7]\n"),
              HasSubstr("coupling: pillow-bed: listed twice"));
  EXPECT_THAT(load_error("about: t\nobjects:\n  bed: {rooms: {bedroom: 1}}\n  pillow: {rooms: {bedroom: 1}}\n"
                         "coupling:\n  - [bed, pillow, 1.5]\n"),
              HasSubstr("value must be in [-1, 1]"));
  EXPECT_THAT(load_error("about: t\nobjects:\n  bed: {rooms: {bedroom: 1}}\nmeaningless: [Bed]\n"),
              HasSubstr("meaningless: \"Bed\" is also a name of bed"));
  EXPECT_THAT(load_error("about: t\nobjects:\n  bed: {rooms: {bedroom: 1}}\nintents:\n  bed: [sleep]\n  sofa: [relax]\n"),
              HasSubstr("intents.sofa: unknown category"));
  EXPECT_THAT(load_error("about: t\nobjects:\n  bed: {rooms: {bedroom: 1}, synonyms: [cot]}\nintents:\n  bed: [the cot]\n"),
              HasSubstr("is an object name of bed"));
}

TEST(KnowledgeBase, ModifiersAndRoomAdjacency) {
  const auto kb = KnowledgeBase::from_files(
      {{"rooms.yaml", kRooms},
       {"objects.yaml", "about: t\nobjects:\n  bed: {rooms: {bedroom: 1}}\nmodifiers: [Red, big]\n"
                        "adjacency:\n  - [bedroom, kitchen, 0.4]\n  - [kitchen, kitchen, 1]\n"}});
  EXPECT_TRUE(kb.is_modifier("red"));
  EXPECT_EQ(kb.read_label("big_red_bed"), kb.category_index("bed"));
  EXPECT_FALSE(kb.read_label("dog_bed").has_value());  // "dog" is no modifier
  EXPECT_FALSE(kb.read_label("bed_red").has_value());  // modifiers lead, they do not trail
  EXPECT_EQ(kb.room_adjacency(0, 1), 0.4);
  EXPECT_EQ(kb.room_adjacency(1, 0), 0.4);  // symmetric
  EXPECT_EQ(kb.room_adjacency(1, 1), 1.0);
  EXPECT_EQ(kb.room_adjacency(0, 0), 0.0);  // not listed
  const std::string bed = "about: t\nobjects:\n  bed: {rooms: {bedroom: 1}}\n";
  EXPECT_THAT(load_error(bed + "modifiers: [bed]\n"), HasSubstr("modifiers: \"bed\" is an object name of bed"));
  EXPECT_THAT(load_error(bed + "modifiers: [dark red]\n"), HasSubstr("must be a single word"));
  EXPECT_THAT(load_error(bed + "adjacency:\n  - [bedroom, kitchn, 0.5]\n"),
              HasSubstr("adjacency: unknown room type \"kitchn\" (did you mean kitchen?)"));
  EXPECT_THAT(load_error(bed + "adjacency:\n  - [bedroom, kitchen, 0]\n"),
              HasSubstr("adjacency: bedroom-kitchen: value must be in (0, 1], got 0"));
  EXPECT_THAT(load_error(bed + "adjacency:\n  - [bedroom, kitchen, 0.5]\n  - [kitchen, bedroom, 0.5]\n"),
              HasSubstr("adjacency: kitchen-bedroom: listed twice"));
}

TEST(KnowledgeBase, TypicalRoomAreas) {
  const std::string bed = "about: t\nobjects:\n  bed: {rooms: {bedroom: 1}}\n";
  const auto kb = KnowledgeBase::from_files({{"rooms.yaml", kRooms}, {"objects.yaml", bed + "areas: {bedroom: [9.3, 35.7]}\n"}});
  ASSERT_TRUE(kb.room_area(0).has_value());
  EXPECT_EQ(kb.room_area(0)->small, 9.3);
  EXPECT_EQ(kb.room_area(0)->large, 35.7);
  EXPECT_FALSE(kb.room_area(1).has_value());  // kitchen: not listed
  EXPECT_THAT(load_error(bed + "areas: {kitchn: [4, 20]}\n"),
              HasSubstr("areas: unknown room type \"kitchn\" (did you mean kitchen?)"));
  EXPECT_THAT(load_error(bed + "areas: {kitchen: [20, 4]}\n"), HasSubstr("areas.kitchen: need 0 < small < large"));
  EXPECT_THAT(load_error(bed + "areas: {kitchen: [0, 4]}\n"), HasSubstr("areas.kitchen: need 0 < small < large"));
  EXPECT_THAT(load_error(bed + "areas: {kitchen: [4, .nan]}\n"), HasSubstr("areas.kitchen: need 0 < small < large"));
  EXPECT_THAT(load_error(bed + "areas: {kitchen: 4}\n"), HasSubstr("areas.kitchen: expected [small, large] in m²"));
  EXPECT_THAT(load_error(bed + "areas: {kitchen: [four, 9]}\n"), HasSubstr("areas.kitchen: expected two numbers"));
  EXPECT_THAT(load_error(bed + "areas: {kitchen: [4, 9], kitchen: [5, 9]}\n"), HasSubstr("kitchen"));
  // The embedded knowledge base gives areas to the types the room-size guides list, none to a hallway.
  const auto& embedded = *KnowledgeBase::embedded();
  const auto& rooms = embedded.rooms();
  const auto index = [&](const std::string& r) { return static_cast<std::size_t>(std::find(rooms.begin(), rooms.end(), r) - rooms.begin()); };
  EXPECT_TRUE(embedded.room_area(index("bathroom")).has_value());
  EXPECT_LT(embedded.room_area(index("bathroom"))->large, embedded.room_area(index("living_room"))->large);
  EXPECT_FALSE(embedded.room_area(index("hallway")).has_value());
}

TEST(KnowledgeBase, TypicalFurnitureSizes) {
  const std::string objects = "about: t\nobjects:\n  bed: {rooms: {bedroom: 1}}\n  stove: {rooms: {kitchen: 1}}\n";
  const std::string bed = "sizes:\n  bed: {length: [1.91, 2.13], width: [0.99, 1.93], height: [0.45, 0.66], source: guide}\n";
  const auto kb = KnowledgeBase::from_files({{"rooms.yaml", kRooms}, {"objects.yaml", objects + bed}});
  ASSERT_TRUE(kb.object_size(0).has_value());
  EXPECT_EQ(kb.object_size(0)->length.small, 1.91);
  EXPECT_EQ(kb.object_size(0)->width.large, 1.93);
  EXPECT_EQ(kb.object_size(0)->height.small, 0.45);
  EXPECT_FALSE(kb.object_size(1).has_value());  // stove: not listed
  auto size_error = [&](const std::string& entry) { return load_error(objects + "sizes:\n  " + entry + "\n"); };
  const std::string dims = "length: [0.76, 0.91], width: [0.64, 0.74], height: [0.91, 1.04]";
  EXPECT_EQ(size_error("stove: {" + dims + ", source: s}"), "");
  EXPECT_THAT(size_error("stov: {" + dims + ", source: s}"), HasSubstr("sizes: unknown category \"stov\" (did you mean stove?)"));
  EXPECT_THAT(size_error("stove: {" + dims + ", sorce: s}"), HasSubstr("sizes.stove: unknown key `sorce` (did you mean source?)"));
  EXPECT_THAT(size_error("stove: {" + dims + "}"), HasSubstr("sizes.stove: missing `source`"));
  EXPECT_THAT(size_error("stove: {length: [0.76, 0.91], width: [0.64, 0.74], source: s}"), HasSubstr("sizes.stove.height: missing"));
  EXPECT_THAT(size_error("stove: {length: [0.91, 0.76], width: [0.64, 0.74], height: [0.91, 1.04], source: s}"),
              HasSubstr("sizes.stove.length: need 0 < small <= large <= 20 m"));
  EXPECT_THAT(size_error("stove: {length: [0.76, 91], width: [0.64, 0.74], height: [0.91, 1.04], source: s}"),
              HasSubstr("sizes.stove.length: need 0 < small <= large <= 20 m"));
  EXPECT_THAT(size_error("stove: {length: [0.76, .nan], width: [0.64, 0.74], height: [0.91, 1.04], source: s}"),
              HasSubstr("need 0 < small <= large"));
  EXPECT_THAT(size_error("stove: {length: 0.8, width: [0.64, 0.74], height: [0.91, 1.04], source: s}"),
              HasSubstr("sizes.stove.length: expected [small, large] in m"));
  EXPECT_THAT(size_error("stove: {length: [wide, 1], width: [0.64, 0.74], height: [0.91, 1.04], source: s}"),
              HasSubstr("sizes.stove.length: expected two numbers"));
  EXPECT_THAT(size_error("stove: {length: [0.6, 0.7], width: [0.64, 0.74], height: [0.91, 1.04], source: s}"),
              HasSubstr("sizes.stove: width is the shorter side"));
  EXPECT_THAT(load_error(objects + bed + "  bed: {" + dims + ", source: s}\n"), HasSubstr("bed"));
  // The embedded knowledge base sizes the furniture public guides list, and not a chest of drawers.
  const auto& embedded = *KnowledgeBase::embedded();
  for (const char* sized : {"bed", "sofa", "toilet", "bathtub", "counter", "table", "sink"})
    EXPECT_TRUE(embedded.object_size(*embedded.category_index(sized)).has_value()) << sized;
  EXPECT_FALSE(embedded.object_size(*embedded.category_index("chest_of_drawers")).has_value());
  EXPECT_LT(embedded.object_size(*embedded.category_index("toilet"))->length.large,
            embedded.object_size(*embedded.category_index("bed"))->length.small);
}

TEST(KnowledgeBase, RoomsAndConnectionsCountedInHomes) {
  const std::string objects = "about: t\nobjects:\n  bed: {rooms: {bedroom: 1}}\n";
  const std::string counts = "counted_rooms: {bedroom: 146.5, kitchen: 0}\ncounted_connections:\n  - [bedroom, kitchen, 4.83]\n"
                             "  - [bedroom, bedroom, 6.5]\n";
  const auto kb = KnowledgeBase::from_files({{"rooms.yaml", kRooms}, {"objects.yaml", objects + counts}});
  EXPECT_EQ(kb.counted_rooms(0), 146.5);
  EXPECT_EQ(kb.counted_rooms(1), 0.0);
  EXPECT_EQ(kb.counted_connections(0, 1), 4.83);
  EXPECT_EQ(kb.counted_connections(1, 0), 4.83);  // [a, b] is [b, a]
  EXPECT_EQ(kb.counted_connections(0, 0), 6.5);   // two bedrooms may connect
  EXPECT_EQ(kb.counted_connections(1, 1), 0.0);
  auto error = [&](const std::string& yaml) { return load_error(objects + yaml); };
  EXPECT_THAT(error("counted_rooms: {bedrom: 3}\n"), HasSubstr("counted_rooms: unknown room type \"bedrom\" (did you mean bedroom?)"));
  EXPECT_THAT(error("counted_rooms: {bedroom: -1}\n"), HasSubstr("counted_rooms.bedroom: must be a finite count >= 0, got -1"));
  EXPECT_THAT(error("counted_rooms: {bedroom: .nan}\n"), HasSubstr("counted_rooms.bedroom: must be a finite count"));
  EXPECT_THAT(error("counted_rooms: {bedroom: many}\n"), HasSubstr("counted_rooms.bedroom: expected a number"));
  EXPECT_THAT(error("counted_rooms: [bedroom]\n"), HasSubstr("counted_rooms: expected a mapping"));
  EXPECT_THAT(error("counted_connections:\n  - [bedroom, kitchen, 0]\n"), HasSubstr("counted_connections: bedroom-kitchen: value must be in (0, inf)"));
  EXPECT_THAT(error("counted_connections:\n  - [bedroom, kitchen, 1]\n  - [kitchen, bedroom, 2]\n"), HasSubstr("listed twice"));
  EXPECT_THAT(error("counted_connections:\n  - [bedroom, kichen, 1]\n"), HasSubstr("counted_connections: unknown room type \"kichen\""));
  EXPECT_THAT(error("counted_roms: {bedroom: 1}\n"), HasSubstr("unknown key `counted_roms` (did you mean counted_rooms?)"));
  // Two files may not both count one room type.
  try {
    KnowledgeBase::from_files({{"rooms.yaml", kRooms}, {"objects.yaml", objects + "counted_rooms: {bedroom: 1}\n"},
                               {"more.yaml", "about: t\ncounted_rooms: {bedroom: 2}\n"}});
    ADD_FAILURE() << "accepted bedroom counted twice";
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), HasSubstr("more.yaml:2: counted_rooms.bedroom: listed twice"));
  }
  // The embedded knowledge base counts the 50 homes of data/knowledge/layouts.yaml.
  const auto& embedded = *KnowledgeBase::embedded();
  const auto room = [&](const char* type) {
    return static_cast<std::size_t>(std::find(embedded.rooms().begin(), embedded.rooms().end(), type) - embedded.rooms().begin());
  };
  EXPECT_EQ(embedded.counted_rooms(room("bedroom")), 146.5);
  EXPECT_EQ(embedded.counted_connections(room("hallway"), room("bedroom")), 119.83);
  EXPECT_EQ(embedded.counted_rooms(room("nursery")), 0.0);
}

TEST(KnowledgeBase, LoadsFromADirectory) {
  const auto dir = test_support::scratch_dir("kb_dir_test");
  std::ofstream(dir / "a_rooms.yaml") << kRooms;
  std::ofstream(dir / "b_objects.yaml") << "about: t\nobjects:\n  stove: {rooms: {kitchen: 1}, synonyms: [hob]}\n";
  std::ofstream(dir / "notes.txt") << "ignored";
  const auto kb = KnowledgeBase::load_directory(dir);
  EXPECT_EQ(kb.rooms().size(), 2u);
  ASSERT_EQ(kb.categories().size(), 1u);
  EXPECT_EQ(kb.resolve("hobs"), 0u);
  std::filesystem::remove_all(dir);
  EXPECT_THROW(KnowledgeBase::load_directory(dir), Error);
}

TEST(KnowledgeBase, VersionChangesWithContent) {
  const std::string objects = "about: t\nobjects:\n  bed: {rooms: {bedroom: 1}}\n";
  const auto a = KnowledgeBase::from_files({{"r", kRooms}, {"o", objects}});
  const auto b = KnowledgeBase::from_files({{"r", kRooms}, {"o", objects + "  crib: {rooms: {bedroom: 1}}\n"}});
  EXPECT_NE(a.version(), b.version());
  EXPECT_EQ(a.version(), KnowledgeBase::from_files({{"r", kRooms}, {"o", objects}}).version());
}

}  // namespace
}  // namespace ssr::reasoning
