#include "ethoarena/wire/calibration.hpp"

#include <gtest/gtest.h>

#include <numbers>
#include <string>

#include "ethoarena/common/error.hpp"
#include "ethoarena/wire/vision_intake.hpp"

namespace ethoarena::wire {
namespace {

constexpr double kPi = std::numbers::pi;

// The example lab of docs/ispace.md: the cameras' x axis runs along the room's y axis and their
// origin sits in the room's lower-right corner (6, 0). By hand: vision (1, 2) is 1 m up the room's
// y axis and 2 m back along -x from that corner, i.e. room (4, 1); a tag facing vision +x faces
// room +y (heading π/2).
constexpr const char* kTurnedLab = "rotation_deg: 90\ntranslation: [6.0, 0.0]\n";

std::string where(const std::string& yaml) {
  try {
    (void)Calibration::parse(yaml, "cal.yaml");
  } catch (const Error& e) {
    return e.what();
  }
  return "no error";
}

TEST(Calibration, IdentityByDefaultPassesPosesUnchanged) {
  const Calibration c;
  EXPECT_TRUE(c.is_identity());
  EXPECT_TRUE(Calibration::parse("scale: 1\n").is_identity());
}

TEST(Calibration, DirectTransformMovesPointsAndTurnsHeadings) {
  const Calibration c = Calibration::parse(kTurnedLab, "cal.yaml");
  const Pose2 room = c.apply({.x = 1.0, .y = 2.0, .heading = 0.0});
  EXPECT_NEAR(room.x, 4.0, 1e-12);
  EXPECT_NEAR(room.y, 1.0, 1e-12);
  EXPECT_NEAR(room.heading, kPi / 2, 1e-12);
  // Headings stay in (-π, π]: facing vision +y (π/2) turns to room -x (π).
  EXPECT_NEAR(std::abs(c.apply({.x = 0, .y = 0, .heading = kPi / 2}).heading), kPi, 1e-12);
  // Scale: a camera calibrated in centimetres.
  const Calibration cm = Calibration::parse("scale: 0.01\n");
  EXPECT_NEAR(cm.apply({.x = 250.0, .y = 100.0, .heading = 0.3}).x, 2.5, 1e-12);
  EXPECT_NEAR(cm.apply({.x = 250.0, .y = 100.0, .heading = 0.3}).heading, 0.3, 1e-15);
}

TEST(Calibration, FitFromMeasuredPairsRecoversTheTransform) {
  // Three tags placed at known room points, read off the cameras (the same lab as above).
  const Calibration c = Calibration::parse(
      "pairs:\n"
      "  - {vision: [0, 0], room: [6, 0]}\n"
      "  - {vision: [1, 0], room: [6, 1]}\n"
      "  - {vision: [0, 1], room: [5, 0]}\n",
      "cal.yaml");
  EXPECT_NEAR(c.rotation_rad(), kPi / 2, 1e-12);
  EXPECT_NEAR(c.scale(), 1.0, 1e-12);
  EXPECT_NEAR(c.tx(), 6.0, 1e-12);
  EXPECT_NEAR(c.ty(), 0.0, 1e-12);
  EXPECT_NEAR(c.residual_rms(), 0.0, 1e-12);
  // Measurement noise of ±1 cm on four pairs: the residual says so and stays under the limit.
  const Calibration noisy = Calibration::parse(
      "pairs:\n"
      "  - {vision: [0, 0], room: [6.01, 0]}\n"
      "  - {vision: [2, 0], room: [6, 2]}\n"
      "  - {vision: [0, 2], room: [4, -0.01]}\n"
      "  - {vision: [2, 2], room: [4, 2]}\n");
  EXPECT_GT(noisy.residual_rms(), 0.001);
  EXPECT_LT(noisy.residual_rms(), 0.01);
  EXPECT_NEAR(noisy.rotation_rad(), kPi / 2, 0.01);
}

TEST(Calibration, MirroredOrMislabelledPairsAreRefusedByTheirResidual) {
  // y flipped: only a reflection maps these, which no positioning system produces.
  const std::string mirrored =
      "pairs:\n"
      "  - {vision: [0, 0], room: [0, 0]}\n"
      "  - {vision: [1, 0], room: [1, 0]}\n"
      "  - {vision: [0, 1], room: [0, -1]}\n";
  EXPECT_NE(where(mirrored).find("cal.yaml:2:"), std::string::npos) << where(mirrored);
  EXPECT_NE(where(mirrored).find("residual"), std::string::npos) << where(mirrored);
  // A generous limit accepts what it was told to.
  EXPECT_NO_THROW((void)Calibration::parse(mirrored + "max_residual: 10\n"));
}

TEST(Calibration, BadFilesNameFileLineAndWhatWasExpected) {
  EXPECT_NE(where("rotation_deg: 90\ncolour: red\n").find("cal.yaml:2:1"), std::string::npos);
  EXPECT_NE(where("scale: -1\n").find("cal.yaml:1:8"), std::string::npos);
  EXPECT_NE(where("translation: [1e300, 0]\n").find("within"), std::string::npos);
  EXPECT_NE(where("scale: .nan\n").find("finite"), std::string::npos);
  EXPECT_NE(where("translation: [1]\n").find("[x, y]"), std::string::npos);
  EXPECT_NE(where("rotation_deg: 1\npairs: []\n").find("either"), std::string::npos);
  EXPECT_NE(where("pairs:\n  - {vision: [0, 0], room: [1, 1]}\n").find("at least 2"),
            std::string::npos);
  EXPECT_NE(
      where("pairs:\n  - {vision: [0, 0], room: [1, 1]}\n  - {vision: [0, 0], room: [2, 2]}\n")
          .find("coincide"),
      std::string::npos);
  EXPECT_NE(where("[1, 2").find("cal.yaml:1:"), std::string::npos);
  EXPECT_NE(where("- a\n- b\n").find("expected a map"), std::string::npos);
  EXPECT_NE(where("max_residual: 0.1\n").find("belongs to a fit"), std::string::npos);
  EXPECT_THROW((void)Calibration::load("/nonexistent/calibration.yaml"), Error);
  EXPECT_THROW(Calibration(0.0, 0.0, 0.0, 0.0), Error);
}

TEST(Calibration, TheIntakePublishesPosesInTheRoomFrame) {
  VisionIntake intake(TagMap::parse("tags: {10: dog}\n"), {}, Calibration::parse(kTurnedLab));
  std::vector<std::vector<std::byte>> datagrams;
  datagrams.push_back(encode(VisionFrame{
      .seq = 1,
      .capture_time_us = 5,
      .objects = {{.id = 10, .pose = {.x = 1.0, .y = 2.0, .heading = 0.0}, .confidence = 1.0F}}}));
  const auto result = intake.process(datagrams, 10);
  ASSERT_EQ(result.poses.size(), 1U);
  EXPECT_NEAR(result.poses[0].pose.x, 4.0, 1e-12);
  EXPECT_NEAR(result.poses[0].pose.y, 1.0, 1e-12);
  EXPECT_NEAR(result.poses[0].pose.heading, kPi / 2, 1e-12);
  // A coordinate the wire allows (finite) but the calibration overflows is dropped and counted.
  VisionIntake huge(TagMap::parse("tags: {10: dog}\n"), {}, Calibration::parse("scale: 1e6\n"));
  std::vector<std::vector<std::byte>> far;
  far.push_back(encode(VisionFrame{
      .seq = 1,
      .capture_time_us = 5,
      .objects = {
          {.id = 10, .pose = {.x = 1e303, .y = 0.0, .heading = 0.0}, .confidence = 1.0F}}}));
  EXPECT_TRUE(huge.process(far, 10).poses.empty());
  EXPECT_EQ(huge.stats().unplaceable, 1U);
}

}  // namespace
}  // namespace ethoarena::wire
