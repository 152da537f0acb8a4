// Launch-file arguments (`args:`, docs/launch.md "Arguments"): defaults, required ones, values from
// --set and NAME:=VALUE, undeclared values refused, `--show-args` and `--check` from the CLI.
#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include "ethoarena/common/error.hpp"
#include "ethoarena/launch/launch_file.hpp"
#include "ethoarena/testing/process.hpp"

namespace ethoarena::launch {
namespace {
using testing::Bin;
using testing::Process;
using testing::TempDir;

constexpr const char* kFile = R"(args:
  rate: {default: "20", description: "ping rate in Hz"}
  count: 5
  tag:
components:
  - name: pong
    binary: ethoarena-pong
  - name: ping
    binary: ethoarena-ping
    args: [--rate, "${rate}"]
    params: {count: "${count}"}
    wait: true
)";

class LaunchArgs : public ::testing::Test {
 protected:
  std::filesystem::path Write(const std::string& name, const std::string& body) {
    const auto path = dir_.path() / name;
    std::ofstream(path) << body;
    return path;
  }
  static ParseOptions NoBinaries(std::map<std::string, std::string> vars = {}) {
    ParseOptions o;
    o.resolve_binaries = false;
    o.check_parameters = false;
    o.variables = std::move(vars);
    return o;
  }
  struct Result {
    int code = -1;
    std::string out;
    std::string err;
  };
  Result Cli(std::vector<std::string> args) {
    args.insert(args.begin(), Bin("ethoarena"));
    Process p(args, {}, dir_.path(), "launch");
    const auto st = p.wait(std::chrono::seconds(30));
    EXPECT_TRUE(st && st->exited);
    return {st && st->exited ? st->code : -1, p.out(), p.err()};
  }
  TempDir dir_;
};

TEST_F(LaunchArgs, DefaultsFillTheVariablesAndSetValuesOverrideThem) {
  const auto file = Write("a.yaml", kFile);
  const LaunchSpec spec = parse_launch_file(file, NoBinaries());
  ASSERT_EQ(spec.args.size(), 3U);
  EXPECT_EQ(spec.args[0].name, "rate");
  EXPECT_EQ(spec.args[0].default_value, "20");
  EXPECT_EQ(spec.args[0].description, "ping rate in Hz");
  EXPECT_EQ(spec.args[1].default_value, "5");
  EXPECT_FALSE(spec.args[2].default_value.has_value());  // `tag:` is required (unused here)
  EXPECT_EQ(spec.components[1].args, (std::vector<std::string>{"--rate", "20"}));
  EXPECT_EQ(spec.components[1].params.at(0).value, "5");
  const LaunchSpec set = parse_launch_file(file, NoBinaries({{"rate", "7"}}));
  EXPECT_EQ(set.components[1].args, (std::vector<std::string>{"--rate", "7"}));
}

TEST_F(LaunchArgs, RequiredArgumentWithoutValueIsAnErrorAtItsUse) {
  const auto file = Write("r.yaml",
                          "args:\n  out:\ncomponents:\n  - name: x\n    binary: "
                          "ethoarena-pong\n    params: {out: \"${out}\"}\n");
  try {
    (void)parse_launch_file(file, NoBinaries());
    ADD_FAILURE() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.where().value_or(SourceLocation{}).line, 6);
    EXPECT_NE(std::string(e.what()).find("'${out}' is not set"), std::string::npos) << e.what();
  }
  EXPECT_NO_THROW((void)parse_launch_file(file, NoBinaries({{"out", "dir"}})));
}

TEST_F(LaunchArgs, ValueForAnUndeclaredArgumentIsAUsageErrorNamingTheDeclaredOnes) {
  const auto file = Write("u.yaml", kFile);
  try {
    (void)parse_launch_file(file, NoBinaries({{"rat", "7"}}));
    ADD_FAILURE() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.category(), ErrorCategory::kUsage);
    EXPECT_NE(std::string(e.what()).find("no argument 'rat'"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("rate, count, tag"), std::string::npos) << e.what();
  }
}

TEST_F(LaunchArgs, BadArgumentSectionsAreErrorsWithLineAndColumn) {
  const std::string tail = "components:\n  - {name: x, binary: y}\n";
  const std::vector<std::pair<std::string, int>> cases = {
      {"args: [a, b]\n", 1},                         // not a mapping
      {"args:\n  9lives: 1\n", 2},                   // name starts with a digit
      {"args:\n  a-b: 1\n", 2},                      // not a name
      {"args:\n  a: {default: 1, colour: 2}\n", 2},  // unknown key
      {"args:\n  a: [1, 2]\n", 2},                   // neither a value nor a mapping
      {"args:\n  " + std::string(kMaxArgumentName + 1, 'a') + ": 1\n", 2},  // too long
  };
  for (const auto& [args, line] : cases) {
    const auto file = Write("b.yaml", args + tail);
    try {
      (void)parse_launch_file(file, NoBinaries());
      ADD_FAILURE() << "no error for " << args;
    } catch (const Error& e) {
      EXPECT_EQ(e.where().value_or(SourceLocation{}).line, line) << args << ": " << e.what();
      EXPECT_EQ(e.where().value_or(SourceLocation{}).file, file.string());
    }
  }
}

TEST_F(LaunchArgs, ShowArgsListsEveryArgumentWithoutValuesOrBinaries) {
  // A binary that does not exist and a required argument: --show-args needs neither.
  const auto file = Write("s.yaml", std::string(kFile) + "  - {name: z, binary: no-such-binary}\n");
  const Result r = Cli({"launch", file.string(), "--show-args"});
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("'rate':\n        ping rate in Hz\n        (default: '20')"),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("'count':\n        (default: '5')"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("'tag':\n        (required)"), std::string::npos) << r.out;
}

TEST_F(LaunchArgs, CheckWorksWithDefaultsAndRosStyleAssignments) {
  const auto file = Write("c.yaml", kFile);
  const Result ok = Cli({"launch", "--check", file.string()});
  EXPECT_EQ(ok.code, 0) << ok.err;
  EXPECT_NE(ok.out.find("2 components OK"), std::string::npos) << ok.out;
  const Result assigned = Cli({"launch", "--check", file.string(), "rate:=30", "count:=2"});
  EXPECT_EQ(assigned.code, 0) << assigned.err;
  const Result typo = Cli({"launch", "--check", file.string(), "rat:=30"});
  EXPECT_EQ(typo.code, 2) << typo.err;
  EXPECT_NE(typo.err.find("no argument 'rat'"), std::string::npos) << typo.err;
  const Result malformed = Cli({"launch", "--check", file.string(), "rate=30"});
  EXPECT_EQ(malformed.code, 2) << malformed.err;
}

// deploy/launch/sst.yaml declares every variable `ethoarena sst run` fills in, with defaults:
// `--check` needs no --set.
TEST_F(LaunchArgs, SstLaunchFileChecksWithoutAnySet) {
  const Result r =
      Cli({"launch", "--check", std::string(ETHOARENA_SOURCE_DIR) + "/deploy/launch/sst.yaml"});
  EXPECT_EQ(r.code, 0) << r.err;
  const Result args =
      Cli({"launch", "--show-args", std::string(ETHOARENA_SOURCE_DIR) + "/deploy/launch/sst.yaml"});
  for (const char* name : {"seed", "scenario", "profile", "model", "out", "frames_out",
                           "frame_rate", "clock", "sync"}) {
    EXPECT_NE(args.out.find(std::string("'") + name + "':"), std::string::npos) << name;
  }
}

}  // namespace
}  // namespace ethoarena::launch
