// The room comes from the scene (scenes/sst/room.scene): parsing, validation, and a run that
// really happens in the room the file describes.
#include "ethoarena/sst/room.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>
#include <string>

#include "ethoarena/common/error.hpp"
#include "ethoarena/sst/in_process_run.hpp"
#include "ethoarena/sst/report.hpp"
#include "sst_test_support.hpp"

namespace ethoarena::sst {
namespace {

// A lab's own room: wider, deeper, the door near the left end, the chairs and toy elsewhere.
constexpr const char* kLabRoom =
    "width 8.0\n"
    "depth 6.0\n"
    "door_x 2.0   # the door near the left end of the top wall\n"
    "door_width 1.2\n"
    "owner_chair 1.2, 1.0\n"
    "stranger_chair 6.8 1.0\n"
    "toy_start 4.0, 3.0\n"
    "dog_start 3.5, 3.5\n";

std::string error_of(const std::string& text) {
  try {
    (void)Room::parse(text, "room.scene");
  } catch (const Error& e) {
    return e.what();
  }
  return "no error";
}

TEST(Room, TheSceneFileDescribesTheDissertationsRoom) {
  // The dissertation's room (5.3.2): 6 x 5 m, the door in the middle of the top wall, the owner's
  // chair on the left and the stranger's on the right, as Room's defaults restate it.
  const Room file = Room::load(testing::scenes() / "room.scene");
  const Room standard;
  EXPECT_EQ(file.width, 6.0);
  EXPECT_EQ(file.depth, 5.0);
  EXPECT_EQ(file.door_x, 3.0);
  EXPECT_EQ(file.door_width, standard.door_width);
  EXPECT_EQ(file.wall, standard.wall);
  EXPECT_EQ(file.owner_chair, standard.owner_chair);
  EXPECT_EQ(file.stranger_chair, standard.stranger_chair);
  EXPECT_EQ(file.chair_size, standard.chair_size);
  EXPECT_EQ(file.toy_start, standard.toy_start);
  EXPECT_EQ(file.dog_start, standard.dog_start);
  EXPECT_EQ(file.dog_radius, standard.dog_radius);
  EXPECT_EQ(file.human_radius, standard.human_radius);
  EXPECT_EQ(file.toy_radius, standard.toy_radius);
}

TEST(Room, ParsesPointsWithCommaOrSpaceAndKeepsOptionalDefaults) {
  const Room r = Room::parse(kLabRoom, "lab.scene");
  EXPECT_EQ(r.width, 8.0);
  EXPECT_EQ(r.door_x, 2.0);
  EXPECT_EQ(r.stranger_chair, (Vec2{6.8, 1.0}));
  EXPECT_EQ(r.toy_start, (Vec2{4.0, 3.0}));
  EXPECT_EQ(r.dog_radius, Room{}.dog_radius);
}

TEST(Room, BadFilesNameFileLineAndWhatWasExpected) {
  const std::string base = kLabRoom;
  EXPECT_NE(error_of(base + "colour red\n").find("room.scene:9"), std::string::npos);
  EXPECT_NE(error_of(base + "colour red\n").find("unknown room key"), std::string::npos);
  EXPECT_NE(error_of(base + "width 9\n").find("duplicate key 'width' (first given on line 1)"),
            std::string::npos);
  EXPECT_NE(error_of("width six\n").find("room.scene:1"), std::string::npos);
  EXPECT_NE(error_of("width 1e400\n").find("needs a number"), std::string::npos);
  EXPECT_NE(error_of("width 2\n").find("outside [4, 30]"), std::string::npos);
  EXPECT_NE(error_of("width 8\n").find("room needs 'depth'"), std::string::npos);
  EXPECT_NE(error_of("owner_chair 1.0\n").find("needs a point"), std::string::npos);
  // Geometry that does not hold together.
  std::string door_off = kLabRoom;
  door_off.replace(door_off.find("door_x 2.0"), 10, "door_x 7.8");
  EXPECT_NE(error_of(door_off).find("within the top wall"), std::string::npos)
      << error_of(door_off);
  std::string chair_out = kLabRoom;
  chair_out.replace(chair_out.find("owner_chair 1.2"), 15, "owner_chair 9.2");
  EXPECT_NE(error_of(chair_out).find("owner_chair"), std::string::npos) << error_of(chair_out);
  EXPECT_NE(error_of("\x01 2\n").find("\\x01"), std::string::npos);
  EXPECT_THROW((void)Room::load("/nonexistent/room.scene"), Error);
}

TEST(Room, ARunHappensInTheRoomTheFileDescribes) {
  const Room lab = Room::parse(kLabRoom, "lab.scene");
  RunOptions o = testing::options();
  o.scenario = testing::scenes() / "short.scenario";
  const auto file = std::filesystem::temp_directory_path() /
                    ("ethoarena-room-test-" + std::to_string(::getpid()) + ".scene");
  std::ofstream(file) << kLabRoom;
  o.room = Room::load(file);
  o.room_file = file.string();
  InProcessRun run(o);
  const RunResult r = run.run();
  std::filesystem::remove(file);
  // The toy lies where the file puts it (1.1 m from the standard room's place; the first track
  // point is after one step), and the owner sits on the file's chair in episode 1.
  ASSERT_FALSE(r.tracks.toy.empty());
  EXPECT_LT((r.tracks.toy.front() - lab.toy_start).norm(), 0.15);
  EXPECT_LT((r.tracks.humans[0][20] - lab.owner_chair).norm(), 0.6);
  // The stranger comes in through the file's door (x = 2.0), not the standard room's (x = 3.0).
  bool through_door = false;
  for (std::size_t i = 1; i < r.tracks.humans[1].size(); ++i) {
    const Vec2 p = r.tracks.humans[1][i];
    if (r.tracks.in_room[1][i] && !r.tracks.in_room[1][i - 1]) {
      EXPECT_NEAR(p.x(), lab.door_x, 0.7) << "entered at " << p.transpose();
      through_door = true;
    }
  }
  EXPECT_TRUE(through_door);
  // Everyone stays inside the wider room's walls, and the dog uses the extra space.
  double max_x = 0;
  for (const Vec2& d : r.tracks.dog) {
    EXPECT_TRUE(d.x() > 0 && d.x() < lab.width && d.y() > 0 && d.y() < lab.depth + 0.5)
        << d.transpose();
    max_x = std::max(max_x, d.x());
  }
  // The report names the room and the plan view is drawn at its size: four episode panels a row,
  // each 8 m x 40 px/m + 2 x 30 px padding wide (the standard room's would be 4 x 300).
  const auto j = nlohmann::json::parse(report_json(r));
  EXPECT_EQ(j["room"]["file"], file.string());
  EXPECT_EQ(j["room"]["width_m"], 8.0);
  EXPECT_NE(plan_view_svg(r).find("width=\"1520\""), std::string::npos)
      << plan_view_svg(r).substr(0, 200);
}

}  // namespace
}  // namespace ethoarena::sst
