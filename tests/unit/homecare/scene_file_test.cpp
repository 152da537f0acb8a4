// The scene file: the shipped apartment as docs/homecare.md describes it, and bad input reported
// with file:line and what was expected.
#include "ethoarena/homecare/scene_file.hpp"

#include <gtest/gtest.h>

#include <string>

#include "ethoarena/common/error.hpp"
#include "homecare_test_support.hpp"

namespace ethoarena::homecare {
namespace {

TEST(SceneFile, ShippedApartmentHasTheFiveRoomsFrontDoorAndBeacons) {
  const Apartment& a = testing::scene().apartment;
  std::vector<std::string> rooms;
  for (const auto& r : a.rooms)
    rooms.push_back(r.name);
  EXPECT_EQ(rooms, (std::vector<std::string>{"living", "kitchen", "hall", "bedroom", "bathroom"}));
  EXPECT_EQ(std::count_if(a.doorways.begin(), a.doorways.end(),
                          [](const Doorway& d) { return d.front_door; }),
            1);
  // Four ceiling beacons per room, each inside its room.
  for (const auto& r : a.rooms) {
    EXPECT_EQ(std::count_if(a.beacons.begin(), a.beacons.end(),
                            [&](const Beacon& b) { return r.contains(b.at.head<2>()); }),
              4)
        << r.name;
  }
  for (const auto& b : a.beacons)
    EXPECT_DOUBLE_EQ(b.at.z(), 2.5);
  // The front door zone is forbidden at night only.
  const auto* z = a.forbidden_at({8.8, 7.4}, 23 * 3600.0);
  ASSERT_NE(z, nullptr);
  EXPECT_EQ(z->name, "front_door");
  EXPECT_EQ(a.forbidden_at({8.8, 7.4}, 12 * 3600.0), nullptr);
  EXPECT_EQ(a.forbidden_at({8.8, 7.4}, 5 * 3600.0 + 59 * 60), z);
  // The bed is a rest place (lying there is normal), the kitchen floor is not.
  EXPECT_NE(a.rest_furniture_at(a.place("bed").at), nullptr);
  EXPECT_EQ(a.rest_furniture_at({8.0, 2.5}), nullptr);
  EXPECT_FALSE(testing::scene().routine.activities.empty());
}

TEST(SceneFile, ParseClock) {
  EXPECT_EQ(parse_clock("00:00"), 0.0);
  EXPECT_EQ(parse_clock("7:05"), 7 * 3600.0 + 300);
  EXPECT_EQ(parse_clock("24:00"), 86400.0);
  for (const char* bad : {"24:01", "7:5", "25:00", "12:60", "-1:00", "12", ":30", "12:3a", ""})
    EXPECT_FALSE(parse_clock(bad).has_value()) << bad;
}

struct BadScene {
  const char* text;
  int line;
  const char* message;
};

class SceneErrors : public ::testing::TestWithParam<BadScene> {};

TEST_P(SceneErrors, NameFileLineAndWhatWasExpected) {
  const std::string base =
      "size 10 8\nroom a 0 0 5 5\nplace p 1 1\nplace dock 2 2 robot\nplace caregiver 3 3 robot\n"
      "beacon A 1 1\nbeacon B 4 1\nbeacon C 1 4\npatrol dock\nroutine 07:00 10 p stand\n";
  const std::string text = base + GetParam().text;
  try {
    (void)parse_scene(text, "t.home");
    FAIL() << "accepted: " << GetParam().text;
  } catch (const Error& e) {
    ASSERT_TRUE(e.where().has_value()) << e.what();
    EXPECT_EQ(e.where()->file, "t.home");
    EXPECT_EQ(e.where()->line, GetParam().line) << e.what();
    EXPECT_NE(std::string(e.what()).find(GetParam().message), std::string::npos) << e.what();
  }
}

INSTANTIATE_TEST_SUITE_P(
    SceneFile, SceneErrors,
    ::testing::Values(
        BadScene{"sofa 1 2 3 4\n", 11, "unknown statement 'sofa'"},
        BadScene{"room b 0 0 x 5\n", 11, "expected a number for x1"},
        BadScene{"room b 4 0 1 5\n", 11, "x0 <= x1"},
        BadScene{"room b 0 0 11 5\n", 11, "outside [0, 10]"},
        BadScene{"forbidden z 0 0 1 1 22:00 6\n", 11, "expected a clock time hh:mm for to"},
        BadScene{"routine 06:00 10 p stand\n", 11, "routine times must increase"},
        BadScene{"routine 08:00 10 nowhere sit\n", 11, "unknown place 'nowhere'"},
        BadScene{"routine 08:00 10 p dance\n", 11, "expected a posture"},
        BadScene{"place p 2 2\n", 11, "defined twice"},
        BadScene{"event 1.5 00:00 01:00 p sit 5\n", 11, "probability 1.5 is outside [0, 1]"},
        BadScene{"furniture f 0 0 1 1 soft\n", 11, "expected 'height <h>' or 'rest'"},
        BadScene{"place q 7 7\n", 11, "is in no room"}, BadScene{"size 5 5\n", 11, "second 'size'"},
        BadScene{"routine 08:00 10 dock stand\n", 11, "a robot's place"}));

TEST(SceneFile, MissingSizeAndTooFewBeaconsAreErrors) {
  EXPECT_THROW((void)parse_scene("room a 0 0 1 1\n", "t.home"), Error);
  try {
    (void)parse_scene(
        "size 5 5\nroom a 0 0 5 5\nplace p 1 1\nbeacon A 1 1\npatrol p\n"
        "routine 07:00 0 p stand\n",
        "t.home");
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("at least 3 beacons"), std::string::npos) << e.what();
  }
}

TEST(SceneFile, OversizedOrBinaryInputIsRefusedWithALocation) {
  const std::string big(kMaxSceneBytes + 1, '#');
  EXPECT_THROW((void)parse_scene(big, "big.home"), Error);
  try {
    (void)parse_scene(std::string("size 10 8\n\x01\x02\xff garbage\n"), "bin.home");
    FAIL();
  } catch (const Error& e) {
    ASSERT_TRUE(e.where().has_value());
    EXPECT_EQ(e.where()->line, 2);
    for (const char c : std::string(e.what()))
      EXPECT_GE(static_cast<unsigned char>(c), 0x20) << "raw control byte in the message";
  }
}

TEST(SceneFile, UnreadableFileIsAnIoError) {
  try {
    (void)load_scene("/nonexistent/apartment.home");
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.category(), ErrorCategory::kIo);
  }
}

}  // namespace
}  // namespace ethoarena::homecare
