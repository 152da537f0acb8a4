// The launch-file parser under hostile input: recursive anchors, complex keys, alias bombs, huge
// and deep files, duplicate keys and numeric fields out of range are errors with file:line:col
// (exit 65 from the CLI), never a crash or unbounded memory. No DDS is used.
#include <gtest/gtest.h>

#include <fstream>
#include <string>
#include <vector>

#include "ethoarena/common/error.hpp"
#include "ethoarena/launch/launch_file.hpp"
#include "ethoarena/testing/process.hpp"

namespace ethoarena::launch {
namespace {
using testing::Bin;
using testing::Process;
using testing::TempDir;

// One component whose binary is not looked up, followed by `tail` (indented as its fields).
std::string Component(const std::string& tail) {
  return "components:\n  - name: pong\n    binary: ethoarena-pong\n" + tail;
}

// "Billion laughs": level n is a mapping of ten aliases of level n-1, 10^levels leaves in all.
std::string AliasBomb(int levels) {
  std::string s = Component("    params:\n      l0: &l0 {");
  for (int k = 0; k < 10; ++k)
    s += (k ? ", k" : "k") + std::to_string(k) + ": x";
  s += "}\n";
  for (int n = 1; n < levels; ++n) {
    s += "      l" + std::to_string(n) + ": &l" + std::to_string(n) + " {";
    for (int k = 0; k < 10; ++k)
      s += (k ? ", k" : "k") + std::to_string(k) + ": *l" + std::to_string(n - 1);
    s += "}\n";
  }
  return s;
}

SourceLocation Where(const Error& e) {
  return e.where().value_or(SourceLocation{});
}

class LaunchFileLimits : public ::testing::Test {
 protected:
  std::filesystem::path Write(const std::string& name, const std::string& body) {
    const auto path = dir_.path() / name;
    std::ofstream(path) << body;
    return path;
  }
  // Parses `body` from a file and returns the error it must raise.
  Error ParseError(const std::string& body) {
    const auto file = Write("bad.yaml", body);
    ParseOptions o;
    o.resolve_binaries = false;
    o.check_parameters = false;
    try {
      (void)parse_launch_file(file, o);
    } catch (const Error& e) {
      EXPECT_TRUE(e.where().has_value()) << e.what();
      EXPECT_EQ(Where(e).file, file.string());
      return e;
    }
    ADD_FAILURE() << "no error for:\n" << body;
    return Error(ErrorCategory::kRuntime, "none");
  }
  LaunchSpec Parse(const std::string& body) {
    ParseOptions o;
    o.resolve_binaries = false;
    o.check_parameters = false;
    return parse_launch_file(Write("good.yaml", body), o);
  }
  TempDir dir_;
};

TEST_F(LaunchFileLimits, RecursiveAnchorIsAnErrorAtTheKeyThatLoops) {
  // Used to recurse until the stack overflowed (SIGSEGV).
  const Error e = ParseError(Component("    params: &p {a: *p}\n"));
  EXPECT_EQ(e.category(), ErrorCategory::kParse);
  EXPECT_EQ(Where(e).line, 4);
  EXPECT_EQ(Where(e).column, 17);  // the key `a`
  EXPECT_NE(std::string(e.what()).find("recursive anchor"), std::string::npos) << e.what();
}

TEST_F(LaunchFileLimits, RecursiveAnchorInAListIsAnError) {
  const Error e = ParseError(Component("    args: &a [x, *a]\n"));
  EXPECT_EQ(Where(e).line, 4);
  EXPECT_NE(std::string(e.what()).find("recursive anchor"), std::string::npos) << e.what();
}

TEST_F(LaunchFileLimits, ComplexKeyIsAnErrorAtTheKey) {
  // Used to escape as a yaml-cpp exception (exit 70, no file name).
  const Error e = ParseError(Component("    params:\n      ? [a, b]\n      : 1\n"));
  EXPECT_EQ(e.category(), ErrorCategory::kParse);
  EXPECT_EQ(Where(e).line, 5);
  EXPECT_EQ(Where(e).column, 9);  // the `[` of the key
  EXPECT_NE(std::string(e.what()).find("plain name"), std::string::npos) << e.what();
}

TEST_F(LaunchFileLimits, MappingAsKeyIsAnError) {
  const Error e = ParseError("{a: 1}: x\n" + Component(""));
  EXPECT_EQ(Where(e).line, 1);
  EXPECT_EQ(Where(e).column, 1);
}

TEST_F(LaunchFileLimits, AliasBombIsRefusedWithinTheNodeBudget) {
  // 10^7 leaves: used to take 2 GB and 13 s before being flattened into parameters.
  const Error e = ParseError(AliasBomb(7));
  EXPECT_EQ(e.category(), ErrorCategory::kParse);
  EXPECT_NE(std::string(e.what()).find("too many YAML nodes once aliases are expanded"),
            std::string::npos)
      << e.what();
  EXPECT_GE(Where(e).line, 5);  // somewhere in the params, where the budget ran out
  EXPECT_LE(Where(e).line, 11);
}

TEST_F(LaunchFileLimits, AliasesWithinTheBudgetAreStillAllowed) {
  const LaunchSpec spec = Parse(
      "components:\n  - name: a\n    binary: x\n    params: &common {rate: 5, gain: 2}\n"
      "  - name: b\n    binary: x\n    params: *common\n");
  ASSERT_EQ(spec.components.size(), 2u);
  ASSERT_EQ(spec.components[1].params.size(), 2u);
  EXPECT_EQ(spec.components[1].params[0].key, "rate");
  EXPECT_EQ(spec.components[1].params[0].value, "5");
}

TEST_F(LaunchFileLimits, TooManyNodesWithoutAliasesAreRefused) {
  std::string list = "    args: [";
  for (int i = 0; i < 30000; ++i)
    list += "a,";
  const Error e = ParseError(Component(list + "a]\n"));
  EXPECT_EQ(Where(e).line, 4);
  EXPECT_NE(std::string(e.what()).find("too many YAML nodes (more than 20000"), std::string::npos)
      << e.what();
}

TEST_F(LaunchFileLimits, DeepNestingIsRefused) {
  std::string deep = "    params: ";
  for (int i = 0; i < 40; ++i)
    deep += "{a: ";
  deep += "1" + std::string(40, '}') + "\n";
  const Error e = ParseError(Component(deep));
  EXPECT_EQ(Where(e).line, 4);
  EXPECT_NE(std::string(e.what()).find("nested deeper than 32"), std::string::npos) << e.what();
}

TEST_F(LaunchFileLimits, FileOverTheSizeLimitIsRefusedBeforeParsing) {
  const Error e = ParseError(Component("") + "# " + std::string(300 * 1024, 'x') + "\n");
  EXPECT_EQ(e.category(), ErrorCategory::kParse);
  EXPECT_NE(std::string(e.what()).find("more than the limit of 262144 bytes"), std::string::npos)
      << e.what();
}

TEST_F(LaunchFileLimits, DuplicateKeyIsAnError) {
  const Error e = ParseError(Component("    restart: never\n    restart: always\n"));
  EXPECT_EQ(Where(e).line, 5);
  EXPECT_EQ(Where(e).column, 5);
  EXPECT_NE(std::string(e.what()).find("key 'restart' is given twice"), std::string::npos)
      << e.what();
}

TEST_F(LaunchFileLimits, SecondDocumentIsAnError) {
  const Error e = ParseError(Component("") + "---\n" + Component(""));
  EXPECT_EQ(Where(e).line, 4);
  EXPECT_NE(std::string(e.what()).find("one YAML document"), std::string::npos) << e.what();
}

TEST_F(LaunchFileLimits, DirectoryIsAnIoError) {
  ParseOptions o;
  try {
    (void)parse_launch_file(dir_.path(), o);
    ADD_FAILURE() << "a directory was accepted";
  } catch (const Error& e) {
    EXPECT_EQ(e.category(), ErrorCategory::kIo);
  }
}

struct BadNumber {
  std::string line;   // a top-level line, or a component field when it starts with spaces
  std::string field;  // named in the message
  std::string range;  // named in the message
};

class LaunchFileNumbers : public LaunchFileLimits,
                          public ::testing::WithParamInterface<BadNumber> {};

TEST_P(LaunchFileNumbers, OutOfRangeValueNamesFieldRangeAndPosition) {
  const BadNumber& p = GetParam();
  const bool component = p.line.rfind("    ", 0) == 0;
  const std::string body = component ? Component(p.line + "\n") : p.line + "\n" + Component("");
  const Error e = ParseError(body);
  EXPECT_EQ(e.category(), ErrorCategory::kValidation);
  EXPECT_EQ(Where(e).line, component ? 4 : 1);
  // The value's column: after "field: ".
  const auto colon = p.line.find(": ");
  EXPECT_EQ(Where(e).column, static_cast<int>(colon + 3));
  const std::string what = e.what();
  EXPECT_NE(what.find(p.field + " must be"), std::string::npos) << what;
  EXPECT_NE(what.find(p.range), std::string::npos) << what;
}

INSTANTIATE_TEST_SUITE_P(
    Fields, LaunchFileNumbers,
    ::testing::Values(
        BadNumber{"grace_period: -1", "grace_period", "0..3600"},
        BadNumber{"grace_period: nan", "grace_period", "0..3600"},
        BadNumber{"grace_period: .nan", "grace_period", "0..3600"},
        BadNumber{"grace_period: 1e300", "grace_period", "0..3600"},
        BadNumber{"grace_period: .inf", "grace_period", "0..3600"},
        BadNumber{"grace_period: 3 s", "grace_period", "0..3600"},
        BadNumber{"startup_timeout: 0", "startup_timeout", "more than 0..3600"},
        BadNumber{"startup_timeout: -5", "startup_timeout", "more than 0..3600"},
        BadNumber{"startup_timeout: 1e9", "startup_timeout", "more than 0..3600"},
        BadNumber{"domain: 233", "domain", "0..232"}, BadNumber{"domain: -1", "domain", "0..232"},
        BadNumber{"domain: 1.5", "domain", "0..232"}, BadNumber{"domain: 0x10", "domain", "0..232"},
        BadNumber{"    max_restarts: -1", "max_restarts", "0..1000"},
        BadNumber{"    max_restarts: 2.5", "max_restarts", "0..1000"},
        BadNumber{"    max_restarts: 1001", "max_restarts", "0..1000"},
        BadNumber{"    max_restarts: 99999999999999999999999", "max_restarts", "0..1000"}));

TEST_F(LaunchFileLimits, ValuesAtTheEndsOfTheRangesAreAccepted) {
  const LaunchSpec low = Parse("domain: 0\ngrace_period: 0\nstartup_timeout: 0.001\n" +
                               Component("    max_restarts: 0\n"));
  EXPECT_EQ(low.domain, 0);
  EXPECT_EQ(low.grace_period_s, 0.0);
  EXPECT_EQ(low.startup_timeout_s, 0.001);
  EXPECT_EQ(low.components.at(0).max_restarts, 0);
  const LaunchSpec high = Parse("domain: 232\ngrace_period: 3600\nstartup_timeout: 3600\n" +
                                Component("    max_restarts: 1000\n"));
  EXPECT_EQ(high.domain, 232);
  EXPECT_EQ(high.grace_period_s, 3600.0);
  EXPECT_EQ(high.startup_timeout_s, 3600.0);
  EXPECT_EQ(high.components.at(0).max_restarts, 1000);
}

TEST_F(LaunchFileLimits, NumericFieldTakesAVariable) {
  ParseOptions o;
  o.resolve_binaries = false;
  o.check_parameters = false;
  o.variables = {{"g", "2.5"}};
  const LaunchSpec spec =
      parse_launch_file(Write("v.yaml", "grace_period: ${g}\n" + Component("")), o);
  EXPECT_EQ(spec.grace_period_s, 2.5);
}

// The CLI: each reproduction is exit 65 with file:line:col on stderr.
struct CliCase {
  std::string name;
  std::string body;
  std::string where;  // ":line:col" expected after the file name; empty: any position
};

class LaunchFileCli : public LaunchFileLimits, public ::testing::WithParamInterface<CliCase> {};

TEST_P(LaunchFileCli, LaunchExits65WithFileLineCol) {
  const CliCase& c = GetParam();
  const auto file = Write("bad.yaml", c.body);
  Process p({Bin("ethoarena"), "launch", file.string()}, {}, dir_.path(), "launch");
  const auto status = p.wait(std::chrono::seconds(30));
  ASSERT_TRUE(status.has_value()) << "ethoarena launch did not end";
  EXPECT_TRUE(status->exited) << "killed by signal " << status->code;
  EXPECT_EQ(status->code, 65) << p.output();
  const std::string prefix = file.string() + (c.where.empty() ? ":" : c.where);
  EXPECT_NE(p.err().find(prefix), std::string::npos) << p.err();
}

INSTANTIATE_TEST_SUITE_P(
    Reproductions, LaunchFileCli,
    ::testing::Values(
        CliCase{"RecursiveAnchor", Component("    params: &p {a: *p}\n"), ":4:17:"},
        CliCase{"ComplexKey", Component("    params:\n      ? [a, b]\n      : 1\n"), ":5:9:"},
        CliCase{"AliasBomb", AliasBomb(7), ""},
        CliCase{"NegativeGracePeriod", "grace_period: -1\n" + Component(""), ":1:15:"}),
    [](const auto& info) { return info.param.name; });

}  // namespace
}  // namespace ethoarena::launch
