#include "ethoarena/five/rule_table.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "ethoarena/common/error.hpp"
#include "ethoarena/five/presets.hpp"
#include "ethoarena/five/reference.hpp"

namespace ethoarena::five {
namespace {

TEST(FiveRuleTable, ReadsCsvWithHeaderCommentsAndDontCare) {
  const auto t = parse_rule_table("# a comment\ns1,s2,q\n1, NaN ,3\n,2,4 # trailing\n\n", "t.csv");
  EXPECT_EQ(t.names, (std::vector<std::string>{"s1", "s2", "q"}));
  ASSERT_EQ(t.rows(), 2u);
  EXPECT_EQ(t.at(0, 0), 1);
  EXPECT_TRUE(std::isnan(t.at(0, 1)));
  EXPECT_TRUE(std::isnan(t.at(1, 0)));
  EXPECT_EQ(t.at(1, 2), 4);
}

TEST(FiveRuleTable, ReadsWhitespaceTablesLikeTheFriqReference) {
  const auto t = parse_rule_table("-1 -1 -0.2094 -1 -1 -12.5\n1 1 0.2094 1 1 1325.14\n");
  EXPECT_TRUE(t.names.empty());
  EXPECT_EQ(t.columns, 6u);
  EXPECT_EQ(t.rows(), 2u);
  EXPECT_EQ(t.at(1, 5), 1325.14);
}

TEST(FiveRuleTable, RoundTripsBitExactly) {
  std::vector<double> q(2268);
  for (std::size_t i = 0; i < q.size(); ++i)
    q[i] = std::sin(double(i)) * 1e3 / 7.0;
  const RuleBase rb = presets::cartpole_full_grid_rule_base(q);
  const auto t = to_rule_table(rb, {"s1", "s2", "s3", "s4", "a", "q"});
  const auto back = parse_rule_table(to_csv(t), "rt.csv");
  EXPECT_EQ(back.names, t.names);
  ASSERT_EQ(back.values.size(), t.values.size());
  for (std::size_t i = 0; i < t.values.size(); ++i)
    EXPECT_EQ(back.values[i], t.values[i]);
  auto ves = presets::cartpole_state_ves();
  ves.push_back(presets::cartpole_action_ve());
  RuleBase rb2(ves);
  add_rules(rb2, back);
  const double x[] = {0, -1, -0.1571, -1, 0.2};
  EXPECT_EQ(reference::conclude(rb2, x), reference::conclude(rb, x));
}

TEST(FiveRuleTable, ErrorsNameLineAndColumn) {
  try {
    (void)parse_rule_table("a,b,c\n1,2,3\n3,x,4\n", "e.csv");
    FAIL();
  } catch (const Error& e) {
    ASSERT_TRUE(e.where().has_value());
    EXPECT_EQ(e.where()->line, 3);
    EXPECT_EQ(e.where()->column, 3);
    EXPECT_NE(std::string(e.what()).find("expected a number"), std::string::npos);
  }
  try {
    (void)parse_rule_table("1 2 3\n1 2\n", "e.txt");
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.where()->line, 2);
    EXPECT_NE(std::string(e.what()).find("expected 3 values"), std::string::npos);
  }
  EXPECT_THROW((void)parse_rule_table("1,NaN\n"), Error);    // consequent must be finite
  EXPECT_THROW((void)parse_rule_table("1,inf,2\n"), Error);  // antecedent infinite
  EXPECT_THROW((void)parse_rule_table("5\n"), Error);        // one column
  auto ves = presets::cartpole_state_ves();
  RuleBase rb(ves);
  EXPECT_THROW(add_rules(rb, parse_rule_table("1,2,3\n")), Error);
}

ErrorCategory CategoryAt(std::string_view text, int line, int column) {
  try {
    (void)parse_rule_table(text, "h.csv");
  } catch (const Error& e) {
    EXPECT_TRUE(e.where().has_value());
    if (e.where()) {
      EXPECT_EQ(e.where()->file, "h.csv");
      EXPECT_EQ(e.where()->line, line) << e.what();
      EXPECT_EQ(e.where()->column, column) << e.what();
    }
    return e.category();
  }
  ADD_FAILURE() << "no error for: " << text;
  return ErrorCategory::kRuntime;
}

TEST(FiveRuleTable, HeaderIsRecognisedByItsNamesNeverByAFailedNumber) {
  // An overflowing number in the first row is an error, not a header that drops the rule.
  EXPECT_EQ(CategoryAt("1e400,2,3\n1,2,3\n", 1, 1), ErrorCategory::kNumeric);
  EXPECT_EQ(CategoryAt("1 2 -1e999\n", 1, 5), ErrorCategory::kNumeric);
  // Names mixed with numbers are a row that does not parse.
  EXPECT_EQ(CategoryAt("1,s2,q\n1,2,3\n", 1, 3), ErrorCategory::kParse);
  // A line of names after the first line is not a header.
  EXPECT_EQ(CategoryAt("s1,s2,q\n1,2,3\ns1,s2,q\n", 3, 1), ErrorCategory::kParse);
  EXPECT_EQ(CategoryAt("1,2,3\n1,2,3.5.1\n", 2, 5), ErrorCategory::kParse);
  // `nan` and `inf` are numbers, not names.
  EXPECT_EQ(CategoryAt("inf,1,2\n", 1, 1), ErrorCategory::kNumeric);
  const auto t = parse_rule_table("nan 1 2\n", "h.csv");
  EXPECT_TRUE(t.names.empty());
  EXPECT_EQ(t.rows(), 1u);
  const auto h = parse_rule_table("_x s2 q\n1 2 3\n", "h.csv");
  EXPECT_EQ(h.names, (std::vector<std::string>{"_x", "s2", "q"}));
  EXPECT_EQ(h.lines, (std::vector<int>{2}));
}

TEST(FiveRuleTable, ExpectedColumnsAreValidationErrorsAtTheirLine) {
  try {
    (void)parse_rule_table("1,2,3\n1,2\n", "c.csv", 3);
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.category(), ErrorCategory::kValidation);
    EXPECT_EQ(e.where()->line, 2);
  }
  EXPECT_THROW((void)parse_rule_table("a,b\n", "c.csv", 3), Error);
}

TEST(FiveRuleTable, RuleOutsideItsUniverseNamesFileAndLine) {
  const auto ve = VagueEnvironment::constant(Universe::colon(0, 0.1, 1), 1.0);
  RuleBase rb({ve, ve});
  const auto t = parse_rule_table("# two rules\n0.5 0.5 1\n\n0.5 7 2\n", "u.txt");
  try {
    add_rules(rb, t);
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.category(), ErrorCategory::kNumeric);
    ASSERT_TRUE(e.where().has_value());
    EXPECT_EQ(e.where()->file, "u.txt");
    EXPECT_EQ(e.where()->line, 4);
    EXPECT_NE(std::string(e.what()).find("u.txt:4"), std::string::npos) << e.what();
  }
}

TEST(FiveRuleTable, DirectoryIsAnIoError) {
  try {
    (void)load_rule_table(std::string(ETHOARENA_TEST_DATA_DIR));
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.category(), ErrorCategory::kIo);
  }
}

}  // namespace
}  // namespace ethoarena::five

namespace ethoarena::five {
namespace {

// The reference 182-rule FRIQ base (tests/data/five): it loads, and the
// QModel and the reference path agree on it.
TEST(FiveRuleTable, LoadsTheReferenceFriqRuleBase) {
  const auto t =
      load_rule_table(std::string(ETHOARENA_TEST_DATA_DIR) + "/five/cartpole_58ep_rulebase.txt");
  ASSERT_EQ(t.rows(), 182u);
  ASSERT_EQ(t.columns, 6u);
  QModel q = presets::cartpole_q_model();
  for (std::size_t r = 0; r < t.rows(); ++r) {
    const double s[] = {t.at(r, 0), t.at(r, 1), t.at(r, 2), t.at(r, 3)};
    q.add_rule(s, t.at(r, 4), t.at(r, 5));
  }
  const RuleBase rb = q.to_rule_base();
  const std::vector<double> s = {1, 0, 0, 0};  // the FRIQ start state, quantised
  std::vector<double> qv(21);
  q.action_values(s, qv);
  double scale = 0;
  for (std::size_t k = 0; k < rb.size(); ++k)
    scale = std::max(scale, std::abs(rb.consequent(k)));
  for (std::size_t v = 0; v < 21; v += 5) {
    const double x[] = {s[0], s[1], s[2], s[3], q.actions()[v]};
    EXPECT_NEAR(qv[v], reference::conclude(rb, x), 1e-12 * scale);
  }
}

}  // namespace
}  // namespace ethoarena::five
