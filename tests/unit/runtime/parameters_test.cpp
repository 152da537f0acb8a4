#include "ethoarena/runtime/parameters.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>

namespace ethoarena::runtime {
namespace {

Parameters Declared() {
  Parameters p;
  p.declare("rate", 20.0, "Hz");
  p.declare("count", 5);
  p.declare("verbose", false);
  p.declare("name", "dog");
  p.declare("arena.width", 4.0);
  return p;
}

TEST(Parameters, DefaultsAndTypedGetters) {
  const Parameters p = Declared();
  EXPECT_DOUBLE_EQ(p.get_double("rate"), 20.0);
  EXPECT_EQ(p.get_int("count"), 5);
  EXPECT_DOUBLE_EQ(p.get_double("count"), 5.0);
  EXPECT_FALSE(p.get_bool("verbose"));
  EXPECT_EQ(p.get_string("name"), "dog");
  EXPECT_THROW((void)p.get_int("rate"), Error);
}

TEST(Parameters, AssignmentConvertsToDeclaredType) {
  Parameters p = Declared();
  p.set_assignment("rate=12.5");
  p.set_assignment("count=7");
  p.set_assignment("verbose=true");
  p.set_assignment("name=a=b");
  EXPECT_DOUBLE_EQ(p.get_double("rate"), 12.5);
  EXPECT_EQ(p.get_int("count"), 7);
  EXPECT_TRUE(p.get_bool("verbose"));
  EXPECT_EQ(p.get_string("name"), "a=b");
  EXPECT_EQ(p.entries().at("rate").source, "--param");
}

TEST(Parameters, UnknownParameterNamesTheKnownOnes) {
  Parameters p = Declared();
  try {
    p.set_assignment("nope=1");
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_EQ(e.category(), ErrorCategory::kValidation);
    EXPECT_NE(std::string(e.what()).find("unknown parameter 'nope'"), std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find("rate"), std::string::npos) << e.what();
  }
}

TEST(Parameters, WrongTypeIsRejected) {
  Parameters p = Declared();
  EXPECT_THROW(p.set_assignment("count=1.5"), Error);
  EXPECT_THROW(p.set_assignment("rate=fast"), Error);
  EXPECT_THROW(p.set_assignment("verbose=maybe"), Error);
  EXPECT_THROW(p.set_assignment("rate=nan"), Error);
  EXPECT_THROW(p.set_assignment("novalue"), Error);
  EXPECT_THROW(p.set_assignment("=3"), Error);
}

TEST(Parameters, RedeclarationThrows) {
  Parameters p = Declared();
  EXPECT_THROW(p.declare("rate", 1.0), Error);
}

TEST(Parameters, YamlNestedMapsFlattenToDottedNames) {
  Parameters p = Declared();
  p.load_yaml_text("rate: 10\narena:\n  width: 6.5\nname: rex\n", "p.yaml");
  EXPECT_DOUBLE_EQ(p.get_double("rate"), 10.0);
  EXPECT_DOUBLE_EQ(p.get_double("arena.width"), 6.5);
  EXPECT_EQ(p.get_string("name"), "rex");
  EXPECT_EQ(p.entries().at("name").source, "p.yaml:4");
}

TEST(Parameters, YamlUnknownKeyReportsFileAndLine) {
  Parameters p = Declared();
  try {
    p.load_yaml_text("rate: 10\n\nspeed: 3\n", "p.yaml");
    FAIL();
  } catch (const Error& e) {
    ASSERT_TRUE(e.where().has_value());
    EXPECT_EQ(e.where()->file, "p.yaml");
    EXPECT_EQ(e.where()->line, 3);
    EXPECT_NE(std::string(e.what()).find("p.yaml:3:1"), std::string::npos) << e.what();
  }
}

TEST(Parameters, MalformedYamlIsAParseErrorWithLocation) {
  Parameters p = Declared();
  try {
    p.load_yaml_text("rate: [1, 2\n", "bad.yaml");
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.category(), ErrorCategory::kParse);
    ASSERT_TRUE(e.where().has_value());
    EXPECT_EQ(e.where()->file, "bad.yaml");
    EXPECT_GE(e.where()->line, 1);
  }
  EXPECT_THROW(p.load_yaml_text("- 1\n- 2\n", "list.yaml"), Error);
  EXPECT_THROW(p.load_yaml_text("rate: [1, 2]\n", "seq.yaml"), Error);
  EXPECT_THROW(p.load_yaml_text("rate:\n", "null.yaml"), Error);
}

TEST(Parameters, EmptyYamlSetsNothing) {
  Parameters p = Declared();
  p.load_yaml_text("", "empty.yaml");
  EXPECT_DOUBLE_EQ(p.get_double("rate"), 20.0);
}

TEST(Parameters, MissingFileIsAnIoError) {
  Parameters p = Declared();
  try {
    p.load_yaml_file("/nonexistent/params.yaml");
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.category(), ErrorCategory::kIo);
  }
}

TEST(Parameters, DumpListsEveryParameterWithSource) {
  Parameters p = Declared();
  p.set_assignment("count=9");
  const std::string d = p.dump();
  EXPECT_NE(d.find("count = 9  (--param)"), std::string::npos) << d;
  EXPECT_NE(d.find("rate = 20  (default)"), std::string::npos) << d;
}

}  // namespace
}  // namespace ethoarena::runtime
