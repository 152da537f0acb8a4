#include "ethoarena/sst/scenario.hpp"

#include <gtest/gtest.h>

#include "sst_test_support.hpp"

namespace ethoarena::sst {
namespace {

TEST(Scenario, StandardProtocolHasSevenTwoMinuteEpisodes) {
  const Scenario s = Scenario::load(testing::scenes() / "standard.scenario");
  EXPECT_DOUBLE_EQ(s.duration(), 840.0);
  ASSERT_EQ(s.episodes().size(), 7u);
  for (std::size_t i = 0; i < 7; ++i) {
    EXPECT_EQ(s.episodes()[i].number, static_cast<int>(i) + 1);
    EXPECT_DOUBLE_EQ(s.episodes()[i].start, 120.0 * static_cast<double>(i));
    EXPECT_DOUBLE_EQ(s.episode_end(i) - s.episodes()[i].start, 120.0);
  }
  EXPECT_EQ(s.episode_at(250), 3);
}

TEST(Scenario, ParsesTimesTargetsAndComments) {
  const Scenario s = Scenario::parse(
      "duration 2:00  # two minutes\n"
      "episode 1 0 test\n"
      "0    owner appear owner_chair\n"
      "1:05 owner walk_to 2.5,3.0\n"
      "70.5 stranger walk_to owner\n"
      "80   owner throw_toy centre\n"
      "90   owner pet\n",
      "inline.scenario");
  ASSERT_EQ(s.actions().size(), 5u);
  EXPECT_DOUBLE_EQ(s.actions()[1].time, 65.0);
  EXPECT_EQ(s.actions()[1].kind, ActionKind::kWalkTo);
  EXPECT_DOUBLE_EQ(s.actions()[1].target->place.x(), 2.5);
  EXPECT_EQ(s.actions()[2].who, Role::kStranger);
  EXPECT_EQ(s.actions()[2].target->kind, Target::Kind::kPerson);
  EXPECT_EQ(s.actions()[3].kind, ActionKind::kThrowToy);
  EXPECT_EQ(s.actions()[4].where.line, 7);
  EXPECT_EQ(s.episodes()[0].label, "test");
}

struct BadScenario {
  const char* text;
  int line;
  const char* needle;
};
class ScenarioErrors : public ::testing::TestWithParam<BadScenario> {};

TEST_P(ScenarioErrors, NameFileAndLine) {
  try {
    (void)Scenario::parse(GetParam().text, "bad.scenario");
    FAIL() << "accepted: " << GetParam().text;
  } catch (const Error& e) {
    ASSERT_TRUE(e.where());
    EXPECT_EQ(e.where()->file, "bad.scenario");
    EXPECT_EQ(e.where()->line, GetParam().line) << e.what();
    EXPECT_NE(std::string(e.what()).find(GetParam().needle), std::string::npos) << e.what();
  }
}

INSTANTIATE_TEST_SUITE_P(
    Scenario, ScenarioErrors,
    ::testing::Values(BadScenario{"duration 60\n10 owner jump\n", 2, "unknown action 'jump'"},
                      BadScenario{"duration 60\n10 owner enter\n5 owner leave\n", 3, "backwards"},
                      BadScenario{"duration 60\nepisode 1 30\nepisode 2 10\n", 3, "backwards"},
                      BadScenario{"duration 60\n10 butler enter\n", 2, "unknown person"},
                      BadScenario{"duration 60\n10 owner walk_to kitchen\n", 2, "unknown target"},
                      BadScenario{"duration 60\n10 owner walk_to 9,9\n", 2, "outside the room"},
                      BadScenario{"duration 60\n10 owner sit door\n", 2, "sit"},
                      BadScenario{"duration 60\nten owner enter\n", 2, "expected a time"},
                      BadScenario{"duration 60\n10 owner leave now\n", 2, "too many"},
                      BadScenario{"10 owner enter\n", 1, "duration"}));

TEST(Scenario, ErrorsFromAFileNameThatFile) {
  try {
    (void)Scenario::load(testing::data() / "bad" / "unknown_action.scenario");
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(e.where()->file.find("unknown_action.scenario"), std::string::npos);
    EXPECT_EQ(e.where()->line, 5);
  }
}

}  // namespace
}  // namespace ethoarena::sst
