#include "ethoarena/system/launch_file.hpp"

#include <gtest/gtest.h>

#include <string>

#include "ethoarena/common/error.hpp"
#include "sst_test_support.hpp"

namespace ethoarena::testing {
namespace {

const std::map<std::string, std::string> kVars = {{"seed", "1"}, {"clock", "lockstep"}};

Error launch_error(const std::string& text) {
  try {
    const auto lf = system::LaunchFile::parse(text, "bad.yaml", kVars);
    lf.validate(ETHOARENA_BIN_DIR);
  } catch (const Error& e) {
    return e;
  }
  ADD_FAILURE() << "no error for:\n" << text;
  return Error(ErrorCategory::kRuntime, "none");
}

TEST(LaunchFile, StandardSstLaunchFileIsValid) {
  const auto file = std::filesystem::path(ETHOARENA_SOURCE_DIR) / "deploy" / "launch" / "sst.yaml";
  const std::map<std::string, std::string> vars = {
      {"seed", "1"},       {"scenario", "s"},     {"profile", "p"},
      {"model", "m"},      {"out", "o"},          {"frames_out", ""},
      {"frame_rate", "1"}, {"clock", "lockstep"}, {"sync", "lockstep"}};
  const auto lf = system::LaunchFile::load(file, vars);
  EXPECT_EQ(lf.main, "arena");
  EXPECT_EQ(lf.components.size(), 6U);
  EXPECT_NO_THROW(lf.validate(ETHOARENA_BIN_DIR));
}

TEST(LaunchFile, UnknownComponentNamesFileLineAndTheKnownOnes) {
  const Error e = launch_error("components:\n  - name: x\n    executable: ethoarena-nonesuch\n");
  EXPECT_EQ(e.category(), ErrorCategory::kValidation);
  const std::string what = e.what();
  EXPECT_NE(what.find("bad.yaml:2:5"), std::string::npos) << what;
  EXPECT_NE(what.find("unknown executable 'ethoarena-nonesuch'"), std::string::npos) << what;
  EXPECT_NE(what.find("ethoarena-arena"), std::string::npos) << what;
}

TEST(LaunchFile, UnknownParameterNamesItsLineAndTheDeclaredOnes) {
  const Error e = launch_error(
      "components:\n  - name: brain\n    executable: ethoarena-dog-brain\n    params:\n      seed: "
      "1\n"
      "      bogus: 2\n");
  const std::string what = e.what();
  EXPECT_NE(what.find("bad.yaml:6:7"), std::string::npos) << what;
  EXPECT_NE(what.find("unknown parameter 'bogus'"), std::string::npos) << what;
  EXPECT_NE(what.find("profile"), std::string::npos) << what;
}

TEST(LaunchFile, UnknownKeyVariableAndMalformedYamlAreErrors) {
  EXPECT_NE(std::string(
                launch_error(
                    "components:\n  - name: a\n    executable: ethoarena-arena\n    colour: red\n")
                    .what())
                .find("unknown key 'colour'"),
            std::string::npos);
  EXPECT_NE(std::string(launch_error("components:\n  - name: a\n    executable: ethoarena-arena\n  "
                                     "  args: [\"${nope}\"]\n")
                            .what())
                .find("unknown variable '${nope}'"),
            std::string::npos);
  EXPECT_EQ(launch_error("components: [\n").category(), ErrorCategory::kParse);
  EXPECT_NE(std::string(
                launch_error("main: x\ncomponents:\n  - name: a\n    executable: ethoarena-arena\n")
                    .what())
                .find("main component 'x' is not listed"),
            std::string::npos);
}

}  // namespace
}  // namespace ethoarena::testing
