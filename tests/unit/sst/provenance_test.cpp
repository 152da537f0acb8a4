// The report's provenance (docs/sst.md, report.json `program` and `inputs`): the program's version
// and commit, and every file the run read with its SHA-256, so an edited rule base leaves a trace.
#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>

#include "ethoarena/common/sha256.hpp"
#include "ethoarena/sst/in_process_run.hpp"
#include "ethoarena/sst/report.hpp"
#include "sst_test_support.hpp"

namespace ethoarena::sst {
namespace {
namespace fs = std::filesystem;

nlohmann::json short_report(const fs::path& scenes_dir) {
  RunOptions o;
  o.scenario = scenes_dir / "short.scenario";
  o.model = scenes_dir / "dog.model";
  o.profile = Profile::load(scenes_dir / "profiles" / "typical.profile");
  o.room_file = (scenes_dir / "room.scene").string();
  o.room = Room::load(o.room_file);
  InProcessRun run(std::move(o));
  return nlohmann::json::parse(report_json(run.run()));
}

std::map<std::string, std::string> hashes(const nlohmann::json& report) {
  std::map<std::string, std::string> out;
  for (const auto& f : report.at("inputs"))
    out[fs::path(f.at("file").get<std::string>()).filename().string()] = f.at("sha256");
  return out;
}

TEST(Provenance, ReportNamesTheProgramCommitAndEveryInputFileWithItsHash) {
  const auto j = short_report(testing::scenes());
  EXPECT_EQ(j["program"]["version"], ETHOARENA_VERSION);
  // Captured at configure time: a full commit id (maybe "-dirty"), or "unknown" outside git.
  EXPECT_TRUE(std::regex_match(j["program"]["commit"].get<std::string>(),
                               std::regex("[0-9a-f]{40}(-dirty)?|unknown")))
      << j["program"]["commit"];
  std::map<std::string, int> roles;
  for (const auto& f : j["inputs"]) {
    ++roles[f["role"]];
    // The recorded hash is the file's content hash (sha256_file is checked against FIPS vectors).
    EXPECT_EQ(f["sha256"], sha256_file(f["file"].get<std::string>())) << f["file"];
  }
  EXPECT_EQ(roles["scenario"], 1);
  EXPECT_EQ(roles["profile"], 1);
  EXPECT_EQ(roles["model"], 1);
  EXPECT_EQ(roles["room"], 1);
  // Every `secondary` and `state` line of scenes/sst/dog.model (12 + 17).
  EXPECT_EQ(roles["rule_base"], 29);
  const auto h = hashes(j);
  for (const char* f : {"short.scenario", "room.scene", "typical.profile", "dog.model",
                        "DogFollowsStranger.fll",
                        "PlayWithoutOwner.fll"})
    EXPECT_EQ(h.count(f), 1U) << f;
}

TEST(Provenance, EditingARuleBaseChangesOnlyItsRecordedHash) {
  const fs::path dir =
      fs::temp_directory_path() / ("ethoarena-provenance-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::copy(testing::scenes(), dir, fs::copy_options::recursive);
  const auto before = hashes(short_report(dir));
  std::ofstream(dir / "rulebases" / "DogGoesToToy.fll", std::ios::app) << "# edited\n";
  const auto after = hashes(short_report(dir));
  fs::remove_all(dir);
  ASSERT_EQ(before.size(), after.size());
  for (const auto& [file, hash] : before) {
    if (file == "DogGoesToToy.fll") {
      EXPECT_NE(after.at(file), hash);
    } else {
      EXPECT_EQ(after.at(file), hash) << file;
    }
  }
}

}  // namespace
}  // namespace ethoarena::sst
