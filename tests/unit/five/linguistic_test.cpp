#include "ethoarena/five/linguistic.hpp"

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "ethoarena/common/error.hpp"
#include "ethoarena/common/staged_output.hpp"
#include "ethoarena/five/plot.hpp"
#include "ethoarena/five/reference.hpp"

namespace ethoarena::five {
namespace {

const std::string kExample = std::string(ETHOARENA_TEST_DATA_DIR) + "/five/example.fll";

TEST(FiveFll, ReadsVariablesTermsRulesAndSettings) {
  const auto rb = load_fll(kExample);
  EXPECT_EQ(rb.name, "example");
  ASSERT_EQ(rb.inputs.size(), 3u);
  ASSERT_EQ(rb.outputs.size(), 2u);
  EXPECT_EQ(rb.lambda, 3.0);
  EXPECT_EQ(rb.inputs[0].name, "distance");
  EXPECT_EQ(rb.inputs[0].points, 501u);
  EXPECT_EQ(rb.inputs[0].terms[2].shape, Term::Shape::kTrapezoid);
  EXPECT_EQ(rb.inputs[0].terms[2].core(), 9.0);
  EXPECT_EQ(rb.inputs[1].min, -1.0);
  ASSERT_TRUE(rb.inputs[1].colon.has_value());
  EXPECT_EQ(rb.inputs[1].universe().size(), 201u);
  EXPECT_EQ(rb.inputs[2].universe().size(), 1001u);  // the default resolution
  EXPECT_TRUE(rb.outputs[0].singleton());
  EXPECT_FALSE(rb.outputs[1].singleton());
  ASSERT_EQ(rb.rules.size(), 6u);
  EXPECT_EQ(rb.rules[0].antecedents[0], 0u);
  EXPECT_FALSE(rb.rules[0].antecedents[2].has_value());  // missing = don't care
  EXPECT_FALSE(rb.rules[4].antecedents[2].has_value());  // "is any"
  EXPECT_FALSE(rb.rules[4].consequents[1].has_value());
  EXPECT_EQ(rb.rules[5].where.line, 56);
  EXPECT_EQ(*rb.output_index("throttle"), 1u);
}

TEST(FiveFll, CompilesToTheSameRuleBaseTheReferenceUses) {
  const auto lrb = load_fll(kExample);
  const RuleBase rb0 = lrb.to_rule_base(0);
  EXPECT_EQ(rb0.size(), 5u);  // rule 6 says nothing about 'turn'
  EXPECT_EQ(rb0.lambda(), 3.0);
  EXPECT_FALSE(rb0.consequent_ve().has_value());
  EXPECT_TRUE(std::isnan(rb0.antecedents(0)[2]));
  const Reasoner r0 = lrb.compile(0);
  const std::vector<double> hit = {0, 0, NAN};  // rule 1's cores, speed unknown
  EXPECT_EQ(r0.conclude(hit), -1.0);
  const std::vector<double> x = {3.3, 0.25, 1.2};
  EXPECT_NEAR(r0.conclude(x), reference::conclude(rb0, x), 1e-12);
  const RuleBase rb1 = lrb.to_rule_base(1);
  EXPECT_EQ(rb1.size(), 5u);
  ASSERT_TRUE(rb1.consequent_ve().has_value());
  const double y = lrb.compile(1).conclude(x);
  EXPECT_EQ(y, reference::conclude(rb1, x));
  EXPECT_GE(y, 0.0);
  EXPECT_LE(y, 1.0);
}

TEST(FiveFll, RoundTripsThroughText) {
  const auto a = load_fll(kExample);
  const std::string text = to_fll(a);
  const auto b = parse_fll(text, "roundtrip.fll");
  EXPECT_EQ(a, b);
  EXPECT_EQ(to_fll(b), text);
}

TEST(FiveFll, FuzzyliteOpensWhatWeWrite) {
  const std::filesystem::path tool = "/usr/bin/fuzzylite";
  if (!std::filesystem::exists(tool)) GTEST_SKIP() << "Debian package fuzzylite not installed";
  const auto dir =
      std::filesystem::temp_directory_path() /
      ("five-fll-" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) + "-" +
       std::to_string(std::rand()));
  std::filesystem::create_directories(dir);
  const auto lrb = load_fll(kExample);
  LinguisticRuleBase all_dont_care = lrb;
  all_dont_care.rules[3].antecedents = {std::nullopt, std::nullopt, std::nullopt};
  for (const auto& [name, rb] : {std::pair{"ours", lrb}, std::pair{"anyrule", all_dont_care}}) {
    const auto fll = dir / (std::string(name) + ".fll");
    const auto fld = dir / (std::string(name) + ".fld");
    write_file_atomically(fll, to_fll(rb));
    const std::string cmd = tool.string() + " -i " + fll.string() + " -of fld -o " + fld.string() +
                            " -values 2 > " + (dir / "log.txt").string() + " 2>&1";
    ASSERT_EQ(std::system(cmd.c_str()), 0) << read_file(dir / "log.txt");
    const std::string out = read_file(fld);
    EXPECT_NE(out.find("distance angle speed turn throttle"), std::string::npos) << out;
    EXPECT_EQ(out.find("nan nan"), std::string::npos);
    EXPECT_EQ(parse_fll(read_file(fll)), rb);
  }
  std::filesystem::remove_all(dir);
}

struct BadCase {
  std::string text;
  int line;
  int column;
  std::string expected;
};

class FiveFllErrors : public ::testing::TestWithParam<BadCase> {};

TEST_P(FiveFllErrors, NameFileLineColumnAndWhatWasExpected) {
  const auto& c = GetParam();
  try {
    (void)parse_fll(c.text, "bad.fll");
    FAIL() << "no error for:\n" << c.text;
  } catch (const Error& e) {
    EXPECT_EQ(e.category(), ErrorCategory::kParse);
    ASSERT_TRUE(e.where().has_value());
    EXPECT_EQ(e.where()->file, "bad.fll");
    EXPECT_EQ(e.where()->line, c.line) << e.what();
    EXPECT_EQ(e.where()->column, c.column) << e.what();
    EXPECT_NE(std::string(e.what()).find(c.expected), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("bad.fll:"), std::string::npos) << e.what();
  }
}

const std::string kHead =
    "Engine: t\nInputVariable: x\n  range: 0 1\n  term: A Triangle 0 0 1\n"
    "OutputVariable: y\n  range: 0 1\n  term: c Constant 1\nRuleBlock: b\n";

INSTANTIATE_TEST_SUITE_P(
    Cases, FiveFllErrors,
    ::testing::Values(
        BadCase{"", 1, 1, "empty rule base"},
        BadCase{"Engine: t\nInputVariable: x\n  range: 0 one\n", 3, 12, "expected a number"},
        BadCase{"Engine: t\nInputVariable: x\n  range: 1 0\n", 3, 10, "min < max"},
        BadCase{"Engine: t\nInputVariable: x\n  term: A Gaussian 0 1\n", 3, 11,
                "unsupported term type"},
        BadCase{"Engine: t\nInputVariable: x\n  term: A Triangle 0 1\n", 3, 11, "expects 3 values"},
        BadCase{"Engine: t\nInputVariable: x\n  term: A Triangle 0 2 1\n", 3, 20, "non-decreasing"},
        BadCase{"Engine: t\nInputVariable: x\n  colour: red\n", 3, 3, "unknown variable setting"},
        BadCase{"Engine: t\nrange: 0 1\n", 2, 1, "unexpected 'range:'"},
        BadCase{"hello\n", 1, 1, "expected 'key: value'"},
        BadCase{kHead + "  rule: x is A then y is c\n", 9, 9, "expected 'if'"},
        BadCase{kHead + "  rule: if z is A then y is c\n", 9, 12, "unknown input variable 'z'"},
        BadCase{kHead + "  rule: if x is B then y is c\n", 9, 17, "unknown term 'B'"},
        BadCase{kHead + "  rule: if x is A or x is A then y is c\n", 9, 19,
                "'or' is not supported"},
        BadCase{kHead + "  rule: if x is very A then y is c\n", 9, 17, "hedge 'very'"},
        BadCase{kHead + "  rule: if x is A then y is d\n", 9, 29, "unknown term 'd' of output"},
        BadCase{kHead + "  rule: if x is A then\n", 9, 23, "expected an output variable"},
        BadCase{kHead + "  rule: if x is A then y is c with 0.5\n", 9, 31, "rule weights"},
        BadCase{kHead + "  rule: if x is A and x is A then y is c\n", 9, 23, "appears twice"},
        BadCase{"Engine: t\n#five: universe 0 0.1 1\n", 2, 8, "belongs to an InputVariable"},
        BadCase{"Engine: t\n#five: colour 1\n", 2, 8, "unknown FIVE setting"},
        BadCase{"Engine: t\n#five: lambda -1\n", 2, 15, "lambda > 0"},
        BadCase{"Engine: t\nInputVariable: x\nInputVariable: x\n", 3, 16, "defined twice"}));

TEST(FiveFll, SemanticErrorsNameTheRule) {
  const std::string text =
      "Engine: t\nInputVariable: x\n  range: 0 1\n  term: A Triangle 0 0.5 1\n  term: B Triangle 1 "
      "2 3\nOutputVariable: y\n  range: 0 1\n  term: c Constant 1\nRuleBlock: b\n  rule: if x is B "
      "then y is c\n";
  const auto lrb = parse_fll(text, "sem.fll");
  try {
    (void)lrb.to_rule_base(0);
    FAIL();
  } catch (const Error& e) {
    ASSERT_TRUE(e.where().has_value());
    EXPECT_EQ(e.where()->line, 10);
    EXPECT_NE(std::string(e.what()).find("outside its universe"), std::string::npos) << e.what();
  }
  EXPECT_THROW((void)lrb.to_rule_base(3), Error);
}

TEST(FiveFll, DirectoryIsAnIoErrorNotAnEmptyRuleBase) {
  try {
    (void)load_fll(std::filesystem::temp_directory_path());
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.category(), ErrorCategory::kIo);
    EXPECT_NE(std::string(e.what()).find("is a directory"), std::string::npos) << e.what();
  }
}

TEST(FiveFll, EngineOnlyHasNothingToPlotAndWritesNothing) {
  const auto rb = parse_fll("Engine: lonely\n", "lonely.fll");
  const auto dir =
      std::filesystem::temp_directory_path() / ("five-empty-plot-" + std::to_string(::getpid()));
  try {
    (void)write_partition_plots(rb, dir);
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.category(), ErrorCategory::kValidation);
    EXPECT_NE(std::string(e.what()).find("nothing to plot"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(std::filesystem::exists(dir));
}

TEST(FiveFll, MissingFileIsAnIoError) {
  try {
    (void)load_fll("/nonexistent/x.fll");
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.category(), ErrorCategory::kIo);
  }
}

}  // namespace
}  // namespace ethoarena::five

namespace ethoarena::five {
namespace {

// The CLI is built only in full (non core-only) builds; skip where it is absent.
TEST(FiveCli, EvalPrintsJsonAndPlotWritesOneSvgPerVariable) {
  const std::filesystem::path cli = std::filesystem::path(ETHOARENA_BIN_DIR) / "ethoarena";
  if (!std::filesystem::exists(cli)) GTEST_SKIP() << "ethoarena CLI not built";
  const auto dir =
      std::filesystem::temp_directory_path() / ("five-cli-" + std::to_string(std::rand()));
  std::filesystem::create_directories(dir);
  const std::string out = (dir / "eval.json").string();
  const std::string cmd = cli.string() + " five eval --rulebase " + kExample +
                          " --obs 0,0,nan --json --weights --output turn > " + out;
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  const std::string json = read_file(out);
  EXPECT_NE(json.find("\"value\": -1.0"), std::string::npos) << json;
  EXPECT_NE(json.find("\"weights\""), std::string::npos) << json;
  const auto plots = dir / "plots";
  ASSERT_EQ(std::system(
                (cli.string() + " -q five plot --rulebase " + kExample + " --out " + plots.string())
                    .c_str()),
            0);
  for (const char* v : {"distance", "angle", "speed", "turn", "throttle"}) {
    EXPECT_TRUE(std::filesystem::exists(plots / (std::string(v) + ".svg"))) << v;
  }
  const std::string bad =
      cli.string() + " five eval --rulebase " + kExample + " --obs 1,2 2>/dev/null";
  EXPECT_NE(std::system(bad.c_str()), 0);
  std::filesystem::remove_all(dir);
}

// Exit codes of bad rule bases: a directory is an I/O error (74), an FLL file with only `Engine:`
// is bad input data (65) and leaves no output directory.
TEST(FiveCli, DirectoryRuleBaseIsAnIoErrorAndEmptyEngineIsBadData) {
  const std::filesystem::path cli = std::filesystem::path(ETHOARENA_BIN_DIR) / "ethoarena";
  if (!std::filesystem::exists(cli)) GTEST_SKIP() << "ethoarena CLI not built";
  const auto dir =
      std::filesystem::temp_directory_path() / ("five-cli-bad-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir / "rules.fll");
  { std::ofstream(dir / "engine.fll") << "Engine: only\n"; }
  const auto exit_of = [&](const std::string& args) {
    const int status = std::system((cli.string() + " -q " + args + " 2>/dev/null").c_str());
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  };
  EXPECT_EQ(exit_of("five plot --rulebase " + (dir / "rules.fll").string() + " --out " +
                    (dir / "p1").string()),
            74);
  EXPECT_EQ(exit_of("five eval --rulebase " + (dir / "rules.fll").string() + " --obs 1"), 74);
  EXPECT_EQ(exit_of("five plot --rulebase " + (dir / "engine.fll").string() + " --out " +
                    (dir / "p2").string()),
            65);
  EXPECT_FALSE(std::filesystem::exists(dir / "p1"));
  EXPECT_FALSE(std::filesystem::exists(dir / "p2"));
  std::filesystem::remove_all(dir);
}

// example.fll's distance universe is linspace(0, 10, 501), a 0.02 grid. 3.33 lies halfway between
// 3.32 and 3.34 in decimal; in MATLAB's doubles |3.34 - 3.33| < |3.32 - 3.33|, so MATLAB's argmin
// (and every alignment here) picks 3.34, index 167.
TEST(FiveFll, HalfwayObservationAlignsAsMatlab) {
  const auto rb = load_fll(kExample);
  const Universe u = rb.inputs[0].universe();
  ASSERT_EQ(u.size(), 501U);
  for (const Alignment a :
       {Alignment::kArgmin, Alignment::kBisect, Alignment::kFixedResolution, Alignment::kAuto}) {
    EXPECT_EQ(u.align(3.33, a), 167U);
    EXPECT_EQ(u[u.align(3.33, a)], 3.34);
  }
}

// fuzzylite uses these settings and FIVE does not; the parser names each with its line so the
// CLI can warn. Neutral values (`none`, `enabled: true`, `default: nan`, `false`) are not named.
TEST(FiveFll, RecordsTheSettingsFiveDoesNotUse) {
  const auto rb = load_fll(kExample);
  std::vector<std::string> got;
  for (const auto& g : rb.ignored_settings)
    got.push_back(g.key + "=" + g.value + "@" + g.owner + ":" + std::to_string(g.where.line));
  EXPECT_EQ(got,
            (std::vector<std::string>{
                "defuzzifier=WeightedAverage Automatic@turn:28", "aggregation=Maximum@throttle:38",
                "defuzzifier=Centroid 200@throttle:39", "conjunction=AlgebraicProduct@RuleBlock:47",
                "implication=AlgebraicProduct@RuleBlock:49", "activation=General@RuleBlock:50"}));
  const std::string warning = rb.ignored_settings_warning();
  EXPECT_NE(warning.find("implication AlgebraicProduct (RuleBlock, line 49)"), std::string::npos)
      << warning;
  const auto disabled = parse_fll(
      "Engine: e\nInputVariable: x\n  enabled: false\n  range: 0 1\n  term: a Triangle 0 0 1\n",
      "d.fll");
  ASSERT_EQ(disabled.ignored_settings.size(), 1U);
  EXPECT_EQ(disabled.ignored_settings[0].key, "enabled");
  EXPECT_EQ(disabled.ignored_settings[0].where.str(), "d.fll:3:3");
  EXPECT_TRUE(parse_fll("Engine: e\nInputVariable: x\n  range: 0 1\n  term: a Triangle 0 0 1\n")
                  .ignored_settings_warning()
                  .empty());
}

}  // namespace
}  // namespace ethoarena::five
