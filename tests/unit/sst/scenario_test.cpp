#include "ethoarena/sst/scenario.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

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
                      BadScenario{"10 owner enter\n", 1, "duration"},
                      BadScenario{"duration 60\nepisode 1 0\nduration 90\n", 3,
                                  "second 'duration' line (the first is line 1)"},
                      BadScenario{"duration 0\nepisode 1 0\n", 1, "longer than 0 s"},
                      BadScenario{"duration 1e12\nepisode 1 0\n", 1, "limit of 86400 s"},
                      BadScenario{"duration 60\n10 owner enter\n\n", 3, "no 'episode"},
                      BadScenario{"duration 60\nepisode 666666666666666666666666666666 0\n", 2,
                                  "bad episode number"},
                      BadScenario{"duration 60\nepisode 1 0 a\x01"
                                  "b\n",
                                  2, "a\\x01b"}));

TEST(Scenario, AScenarioLastsAtMostOneSimulatedDayUnlessTheLimitIsRaised) {
  EXPECT_DOUBLE_EQ(Scenario::parse("duration 86400\nepisode 1 0\n", "day").duration(), 86400.0);
  try {
    (void)Scenario::parse("duration 86400.5\nepisode 1 0\n", "day.scenario");
    FAIL() << "accepted more than a day";
  } catch (const Error& e) {
    EXPECT_EQ(e.category(), ErrorCategory::kValidation);
    EXPECT_EQ(e.where()->line, 1);
  }
  const ScenarioOptions two_days{.max_duration = 2 * 86400.0};
  EXPECT_DOUBLE_EQ(
      Scenario::parse("duration 1440:00\nepisode 1 0\n", "long", {}, two_days).duration(), 86400.0);
  EXPECT_DOUBLE_EQ(
      Scenario::parse("duration 100000\nepisode 1 0\n", "long", {}, two_days).duration(), 100000.0);
  // A limit that is no positive number is the caller's mistake.
  for (const double bad : {0.0, -1.0, std::nan(""), HUGE_VAL}) {
    try {
      (void)Scenario::parse("duration 60\nepisode 1 0\n", "x", {}, {.max_duration = bad});
      FAIL() << bad;
    } catch (const Error& e) {
      EXPECT_EQ(e.category(), ErrorCategory::kUsage);
    }
  }
}

TEST(Scenario, EpisodesAreRequiredExceptForOneStatementTexts) {
  try {
    (void)Scenario::parse("duration 60\n10 owner enter\n", "none.scenario");
    FAIL() << "accepted a scenario without episodes";
  } catch (const Error& e) {
    ASSERT_TRUE(e.where());
    EXPECT_EQ(e.where()->file, "none.scenario");
    EXPECT_EQ(e.where()->line, 2);
  }
  const Scenario one =
      Scenario::parse("duration 60\n10 owner enter\n", "command", {}, {.require_episodes = false});
  EXPECT_EQ(one.actions().size(), 1u);
}

TEST(Scenario, BinaryJunkIsQuotedEscapedAndCut) {
  const std::string junk = "\x1b]0;owned\x07\xff\xfe" + std::string(5000, 'A');
  try {
    (void)Scenario::parse("duration 60\nepisode 1 0\n10 owner " + junk + "\n", "junk.scenario");
    FAIL();
  } catch (const Error& e) {
    const std::string what = e.what();
    EXPECT_EQ(e.where()->line, 3);
    EXPECT_NE(what.find("'\\x1b]0;owned\\x07\\xff\\xfeAAA"), std::string::npos) << what;
    EXPECT_EQ(what.find('\x1b'), std::string::npos);
    EXPECT_EQ(what.find('\x07'), std::string::npos);
    EXPECT_EQ(what.find('\xff'), std::string::npos);
    EXPECT_NE(what.find("(5012 bytes)"), std::string::npos) << what;
    EXPECT_LT(what.size(), 400u);
  }
}

TEST(Scenario, OversizedFileIsRefusedBeforeItIsRead) {
  const auto file = std::filesystem::temp_directory_path() /
                    ("ethoarena-big-" + std::to_string(::getpid()) + ".scenario");
  {
    std::ofstream out(file);
    out << "duration 60\nepisode 1 0\n";
    out << std::string(kMaxScenarioFileBytes, '#');
  }
  try {
    (void)Scenario::load(file);
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.category(), ErrorCategory::kValidation);
    EXPECT_NE(std::string(e.what()).find("limit of"), std::string::npos) << e.what();
  }
  std::filesystem::remove(file);
}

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
