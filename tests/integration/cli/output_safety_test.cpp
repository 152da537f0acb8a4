// `--out` never destroys what the user had, and bounded inputs (docs/safety.md): every verb that
// writes an output directory, run as a user runs it, in a real process with a real working
// directory.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <string>
#include <vector>

#include "ethoarena/testing/process.hpp"

namespace ethoarena::testing {
namespace {

namespace fs = std::filesystem;

struct Result {
  int code = -1;
  std::string err;
};

class OutputSafety : public ::testing::Test {
 protected:
  /// `ethoarena args…` run in the working directory `cwd` (default: the test's directory).
  Result Run(const std::vector<std::string>& args, const fs::path& cwd = {}) {
    std::vector<std::string> argv = {"/bin/sh", "-c", "cd \"$0\" && exec \"$@\"",
                                     (cwd.empty() ? dir_.path() : cwd).string(), Bin("ethoarena")};
    argv.insert(argv.end(), args.begin(), args.end());
    Process p(argv, {{"ETHOARENA_DOMAIN", "191"}}, dir_.path(), "run" + std::to_string(++runs_));
    const auto status = p.wait(std::chrono::seconds(120));
    EXPECT_TRUE(status.has_value()) << "ethoarena did not finish";
    Result r;
    if (status && status->exited) r.code = status->code;
    r.err = p.err();
    return r;
  }
  static std::string Data(const std::string& relative) {
    return std::string(ETHOARENA_TEST_DATA_DIR) + "/" + relative;
  }
  /// Every name below `dir` (relative), the test's own process logs left out.
  std::set<std::string> Tree(const fs::path& dir) const {
    std::set<std::string> names;
    for (const auto& e : fs::recursive_directory_iterator(dir)) {
      const std::string name = fs::relative(e.path(), dir).string();
      if (name.rfind("run", 0) == 0 && (name.ends_with(".out") || name.ends_with(".err"))) continue;
      names.insert(name);
    }
    return names;
  }
  /// A directory of the user's: a file and a subdirectory.
  fs::path UserDir(const std::string& name) const {
    const fs::path d = dir_.path() / name;
    fs::create_directories(d / "inner");
    std::ofstream(d / "notes.txt") << "x\n";
    return d;
  }
  TempDir dir_;
  int runs_ = 0;
};

TEST_F(OutputSafety, FivePlotIntoTheParentOfTheWorkingDirectoryIsRefused) {
  // The reproduction: mkdir -p p/inner && echo x > p/notes.txt && cd p/inner &&
  // ethoarena five plot --rulebase tests/data/five/example.fll --out ..
  const fs::path p = UserDir("p");
  const Result r =
      Run({"five", "plot", "--rulebase", Data("five/example.fll"), "--out", ".."}, p / "inner");
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find(p.string()), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("parent of the current directory"), std::string::npos) << r.err;
  EXPECT_EQ(Tree(p), (std::set<std::string>{"inner", "notes.txt"}));
  const Result forced =
      Run({"five", "plot", "--rulebase", Data("five/example.fll"), "--out", "..", "--force"},
          p / "inner");
  EXPECT_EQ(forced.code, 2) << forced.err;
  const Result here =
      Run({"five", "plot", "--rulebase", Data("five/example.fll"), "--out", "."}, p / "inner");
  EXPECT_EQ(here.code, 2) << here.err;
  EXPECT_NE(here.err.find("the current directory"), std::string::npos) << here.err;
  EXPECT_EQ(Tree(p), (std::set<std::string>{"inner", "notes.txt"}));
}

TEST_F(OutputSafety, EveryVerbRefusesANonEmptyDirectoryItDidNotWrite) {
  const fs::path mine = UserDir("mine");
  const std::string out = mine.string();
  const std::vector<std::vector<std::string>> verbs = {
      {"five", "plot", "--rulebase", Data("five/example.fll"), "--out", out},
      {"friq", "train", "cartpole", "--out", out},
      {"friq", "reduce", "--rulebase", Data("friq/cartpole_58ep_rulebase.txt"), "--out", out},
      {"friq", "baseline", "sarsa", "cartpole", "--out", out},
      {"sst", "run", "--inprocess", "--out", out},
      {"sst", "run", "--out", out},  // distributed: refused before anything starts
      {"sst", "sweep", "--param", "anxiety=0.5", "--out", out}};
  for (const auto& verb : verbs) {
    const Result r = Run(verb);
    EXPECT_EQ(r.code, 2) << verb[0] << " " << verb[1] << ": " << r.err;
    EXPECT_NE(r.err.find(out), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(".ethoarena-output"), std::string::npos) << r.err;
    EXPECT_EQ(Tree(mine), (std::set<std::string>{"inner", "notes.txt"})) << verb[1];
  }
  // Nothing was created next to it either.
  EXPECT_EQ(Tree(dir_.path()), (std::set<std::string>{"mine", "mine/inner", "mine/notes.txt"}));
}

TEST_F(OutputSafety, AFileIsNeverAnOutputDirectory) {
  const fs::path file = dir_.path() / "keep.txt";
  std::ofstream(file) << "mine\n";
  for (const bool force : {false, true}) {
    std::vector<std::string> args = {"five",  "plot",       "--rulebase", Data("five/example.fll"),
                                     "--out", file.string()};
    if (force) args.push_back("--force");
    const Result r = Run(args);
    EXPECT_EQ(r.code, 2) << r.err;
    EXPECT_NE(r.err.find("not a directory"), std::string::npos) << r.err;
  }
  EXPECT_EQ(ReadFile(file), "mine\n");
}

TEST_F(OutputSafety, MarkedOutputIsReplacedAndForceReplacesAnyDirectory) {
  const fs::path plots = dir_.path() / "plots";
  const std::vector<std::string> plot = {
      "five", "plot", "--rulebase", Data("five/example.fll"), "--out", plots.string()};
  ASSERT_EQ(Run(plot).code, 0);
  EXPECT_NE(ReadFile(plots / ".ethoarena-output").find("ethoarena five plot"), std::string::npos);
  std::ofstream(plots / "stale.svg") << "<svg/>";
  ASSERT_EQ(Run(plot).code, 0);  // written by ethoarena: replaced as a whole
  EXPECT_FALSE(fs::exists(plots / "stale.svg"));

  const fs::path mine = UserDir("mine");
  std::vector<std::string> forced = {"five",  "plot",        "--rulebase", Data("five/example.fll"),
                                     "--out", mine.string(), "--force"};
  ASSERT_EQ(Run(forced).code, 0);
  EXPECT_FALSE(fs::exists(mine / "notes.txt"));
  EXPECT_TRUE(fs::exists(mine / ".ethoarena-output"));
  for (const auto& name : Tree(dir_.path()))
    EXPECT_EQ(name.find(".partial-"), std::string::npos) << name;
}

TEST_F(OutputSafety, SweepAboveTheLimitIsRefusedBeforeItAllocates) {
  const Result fine = Run({"sst", "sweep", "--param", "anxiety=0:1:1e-9"});
  EXPECT_EQ(fine.code, 2) << fine.err;
  EXPECT_NE(fine.err.find("limit of 10000"), std::string::npos) << fine.err;
  EXPECT_EQ(fine.err.find("bad_alloc"), std::string::npos) << fine.err;
  // 101 x 101 points: each parameter is within the limit, the product is not.
  const Result product =
      Run({"sst", "sweep", "--param", "anxiety=0:1:0.01", "--param", "attachment=0:1:0.01"});
  EXPECT_EQ(product.code, 2) << product.err;
  EXPECT_NE(product.err.find("10201 points"), std::string::npos) << product.err;
}

TEST_F(OutputSafety, ScenarioLongerThanTheLimitIsRefusedWithFileAndLine) {
  const fs::path scenario = dir_.path() / "long.scenario";
  std::ofstream(scenario) << "# a very long test\nduration 1e12\nepisode 1 0 all\n";
  const Result r = Run({"sst", "run", "--inprocess", "--scenario", scenario.string(), "--out",
                        (dir_.path() / "out").string()});
  EXPECT_EQ(r.code, 65) << r.err;
  EXPECT_NE(r.err.find("long.scenario:2:"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("limit of 86400 s"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir_.path() / "out"));
  // The distributed run checks the scenario before it starts anything.
  const Result distributed =
      Run({"sst", "run", "--scenario", scenario.string(), "--out", (dir_.path() / "out").string()});
  EXPECT_EQ(distributed.code, 65) << distributed.err;
  EXPECT_NE(distributed.err.find("long.scenario:2:"), std::string::npos) << distributed.err;
  EXPECT_FALSE(fs::exists(dir_.path() / "out"));
  const Result raised_distributed = Run(
      {"sst", "run", "--max-scenario-duration", "1e13", "--out", (dir_.path() / "out").string()});
  EXPECT_EQ(raised_distributed.code, 2) << raised_distributed.err;
  EXPECT_NE(raised_distributed.err.find("needs --inprocess"), std::string::npos);
  // The limit is the user's: lowered below the standard scenario's 14 minutes, it refuses that.
  const Result lowered = Run({"sst", "run", "--inprocess", "--max-scenario-duration", "600",
                              "--out", (dir_.path() / "out").string()});
  EXPECT_EQ(lowered.code, 65) << lowered.err;
  EXPECT_NE(lowered.err.find("840 s is longer than the limit of 600 s"), std::string::npos)
      << lowered.err;
}

TEST_F(OutputSafety, BinaryJunkInAScenarioIsPrintedEscaped) {
  const fs::path scenario = dir_.path() / "junk.scenario";
  std::ofstream(scenario, std::ios::binary)
      << "duration 60\nepisode 1 0 x\n10 owner \x1b[2J\x07\xff" << std::string(500, 'A') << "\n";
  const Result r = Run({"sst", "run", "--inprocess", "--scenario", scenario.string(), "--out",
                        (dir_.path() / "out").string()});
  EXPECT_EQ(r.code, 65) << r.err;
  EXPECT_NE(r.err.find("junk.scenario:3:"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("\\x1b[2J\\x07\\xff"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find('\x1b'), std::string::npos) << "raw escape byte on stderr";
  EXPECT_EQ(r.err.find('\xff'), std::string::npos) << "raw junk byte on stderr";
  EXPECT_LT(r.err.size(), 400u) << "the 500-byte word is cut";
}

}  // namespace
}  // namespace ethoarena::testing
