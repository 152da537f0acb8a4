#include "ethoarena/five/rule_table.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "ethoarena/common/error.hpp"
#include "ethoarena/five/reference.hpp"
#include "ethoarena/five/universe.hpp"
#include "ethoarena/five/vague_environment.hpp"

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
  // A 4-antecedent rule base does not take a 3-column table.
  RuleBase rb(std::vector<VagueEnvironment>(
      4, VagueEnvironment::constant(Universe::colon(-8, 0.016, 8), 1.0)));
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
