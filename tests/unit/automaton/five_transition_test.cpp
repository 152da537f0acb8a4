#include "ethoarena/automaton/five_transition.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "ethoarena/automaton/automaton.hpp"

namespace ethoarena::automaton {
namespace {

const std::filesystem::path kData = std::filesystem::path(ETHOARENA_TEST_DATA_DIR) / "sst";

TEST(FiveTransition, LoadsPublishedExampleRuleBaseAndConcludes) {
  // Dissertation Example 1, DogMissTheOwner: OwnerInTheRoom False -> Increasing, True ->
  // Decreasing.
  const auto f = load_five_transition(kData / "miss_the_owner.fll");
  ASSERT_EQ(f->inputs().size(), 1u);
  EXPECT_EQ(f->inputs()[0].name, "OwnerInTheRoom");
  EXPECT_GT(f->inputs()[0].where.line, 0);
  const double out0 = 0.0, in1 = 1.0;
  EXPECT_DOUBLE_EQ(f->evaluate(std::span(&out0, 1)), 1.0);
  EXPECT_DOUBLE_EQ(f->evaluate(std::span(&in1, 1)), -1.0);
  EXPECT_EQ(output_name(*f), "DogMissTheOwner");
}

TEST(FiveTransition, ClampsObservationsToTheUniverse) {
  const auto f = load_five_transition(kData / "miss_the_owner.fll");
  const double far = 7.0;
  EXPECT_DOUBLE_EQ(f->evaluate(std::span(&far, 1)), -1.0);
}

TEST(FiveTransition, UnknownTermIsAParseErrorWithLine) {
  try {
    (void)load_five_transition(kData / "bad" / "unknown_term.fll");
    FAIL();
  } catch (const Error& e) {
    ASSERT_TRUE(e.where());
    EXPECT_NE(e.where()->file.find("unknown_term.fll"), std::string::npos);
    EXPECT_GT(e.where()->line, 0);
  }
}

TEST(FiveTransition, UnknownVariableInAnAutomatonNamesFileAndLine) {
  Automaton a;
  a.add_input("OwnerInTheRoom");
  a.add_state({.name = "DogMissTheOwner"},
              load_five_transition(kData / "bad" / "unknown_variable.fll"));
  try {
    a.compile();
    FAIL();
  } catch (const Error& e) {
    ASSERT_TRUE(e.where());
    EXPECT_NE(e.where()->file.find("unknown_variable.fll"), std::string::npos);
    EXPECT_EQ(e.where()->line, 8);  // the InputVariable: declaration of the unknown name
    EXPECT_NE(e.detail().find("OwnerInTheRom"), std::string::npos);
  }
}

}  // namespace
}  // namespace ethoarena::automaton
