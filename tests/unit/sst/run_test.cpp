#include <gtest/gtest.h>
#include <unistd.h>

#include <nlohmann/json.hpp>

#include "ethoarena/common/staged_output.hpp"
#include "ethoarena/sst/in_process_run.hpp"
#include "ethoarena/sst/report.hpp"
#include "sst_test_support.hpp"

namespace ethoarena::sst {
namespace {

TEST(InProcessRun, SameSeedGivesByteIdenticalReport) {
  InProcessRun again(testing::options("typical", 1));
  EXPECT_EQ(report_json(testing::standard_run("typical", 1)), report_json(again.run()));
}

TEST(InProcessRun, DifferentSeedsGiveDifferentTracks) {
  const RunResult& a = testing::standard_run("typical", 1);
  const RunResult& b = testing::standard_run("typical", 2);
  ASSERT_EQ(a.tracks.dog.size(), b.tracks.dog.size());
  double max_gap = 0;
  for (std::size_t i = 0; i < a.tracks.dog.size(); ++i) {
    max_gap = std::max(max_gap, (a.tracks.dog[i] - b.tracks.dog[i]).norm());
  }
  EXPECT_GT(max_gap, 0.5);
  EXPECT_NE(report_json(a), report_json(b));
}

TEST(InProcessRun, CoversTheFourteenMinutesInFixedSteps) {
  const RunResult& r = testing::standard_run();
  EXPECT_EQ(r.steps, 8400u);
  EXPECT_EQ(r.trace.size(), 8400u);
  EXPECT_EQ(r.frames.size(), 8400u);
  ASSERT_EQ(r.episodes.size(), 7u);
  double total = 0;
  for (const auto& e : r.episodes) {
    total += e.playing_s + e.exploring_s + e.door_s + e.passive_s + e.circling_s;
    EXPECT_NEAR(e.playing_s + e.exploring_s + e.door_s + e.passive_s + e.circling_s, e.duration_s,
                0.11);
  }
  EXPECT_NEAR(total, 840.0, 0.5);
}

TEST(InProcessRun, PresenceFollowsTheProtocol) {
  const RunResult& r = testing::standard_run();
  const std::vector<std::vector<std::string>> expected = {
      {"owner"}, {"owner", "stranger"}, {"stranger"}, {"owner"}, {}, {"stranger"}, {"owner"}};
  for (int n = 1; n <= 7; ++n)
    EXPECT_EQ(testing::episode(r, n).present, expected[n - 1]) << "episode " << n;
}

TEST(InProcessRun, ParametersChangeWhileRunning) {
  InProcessRun run(testing::options("typical", 1));
  for (int i = 0; i < 100; ++i)
    ASSERT_TRUE(run.step());
  Profile p = run.dog().profile();
  p.anxiety = 1.0;
  run.dog().set_profile(p);
  EXPECT_DOUBLE_EQ(run.dog().input("Anxiety"), 1.0);
  while (run.step()) {
  }
  EXPECT_DOUBLE_EQ(run.result().profile.anxiety, 1.0);
}

TEST(Report, JsonHasTheDocumentedFormat) {
  const auto j = nlohmann::json::parse(report_json(testing::standard_run()));
  EXPECT_EQ(j["format"], "ethoarena.sst.report/1");
  EXPECT_EQ(j["program"]["version"], ETHOARENA_VERSION);
  EXPECT_EQ(j["seed"], 1);
  EXPECT_EQ(j["profile"]["name"], "typical-secure");
  EXPECT_TRUE(j["scenario"].get<std::string>().ends_with("standard.scenario"));
  ASSERT_EQ(j["episodes"].size(), 7u);
  const auto& e = j["episodes"][0];
  EXPECT_EQ(e["episode"], 1);
  EXPECT_EQ(e["start_s"], 0);
  EXPECT_EQ(e["duration_s"], 120);
  EXPECT_EQ(e["present"], nlohmann::json::array({"owner"}));
  for (const char* k : {"playing", "exploring", "door", "passive", "circling"})
    EXPECT_TRUE(e["seconds"].contains(k)) << k;
  for (const char* k : {"owner", "stranger"})
    EXPECT_TRUE(e["contact_s"].contains(k)) << k;
  for (const char* k : {"owner", "stranger", "door", "toy"})
    EXPECT_TRUE(e["near_s"].contains(k)) << k;
  EXPECT_TRUE(j["episodes"][2]["scores"]["separations"].is_array());
  EXPECT_EQ(j["episodes"][2]["scores"]["separations"][0]["who"], "owner");
  EXPECT_EQ(j["episodes"][3]["scores"]["greetings"][0]["who"], "owner");
  EXPECT_EQ(j["secondary_parameters"].size(), 12u);
}

TEST(Report, WritesAllFilesIntoTheDirectory) {
  const auto dir =
      std::filesystem::temp_directory_path() / ("sst_report_" + std::to_string(::getpid()));
  write_report(testing::standard_run(), dir);
  for (const char* f :
       {"report.json", "report.txt", "timeline.csv", "plan_view.svg", "states.svg"}) {
    EXPECT_TRUE(std::filesystem::exists(dir / f)) << f;
  }
  const std::string csv = read_file(dir / "timeline.csv");
  const std::string header = csv.substr(0, csv.find('\n'));
  EXPECT_TRUE(header.starts_with("time_s,episode,class,contact,"));
  EXPECT_NE(header.find("DogGoesToOwner"), std::string::npos);
  EXPECT_NE(header.find("DogMissTheOwner"), std::string::npos);
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 8401);
  EXPECT_NE(read_file(dir / "report.txt").find("Greetings"), std::string::npos);
  EXPECT_NE(read_file(dir / "plan_view.svg").find("<svg"), std::string::npos);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace ethoarena::sst
