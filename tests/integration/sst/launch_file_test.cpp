// deploy/launch/sst.yaml through the one launcher (components/framework/launch): it validates against the
// real component binaries, and a bad SST launch file is an error naming file:line:col and what
// was expected — from the library and from `ethoarena sst run`.
#include "ethoarena/launch/launch_file.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include "ethoarena/common/error.hpp"
#include "ethoarena/testing/process.hpp"
#include "sst_test_support.hpp"

namespace ethoarena::testing {
namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;

launch::ParseOptions sst_parse_options() {
  launch::ParseOptions o;
  o.search_path = {ETHOARENA_BIN_DIR};
  o.variables = cli::sst_launch_variables(standard_options(0, "/tmp/ethoarena_sst_unused"), "");
  return o;
}

Error launch_error(const std::string& text) {
  try {
    (void)launch::parse_launch_text(text, "bad.yaml", sst_parse_options());
  } catch (const Error& e) {
    return e;
  }
  ADD_FAILURE() << "no error for:\n" << text;
  return Error(ErrorCategory::kRuntime, "none");
}

TEST(SstLaunchFile, StandardFileIsValidAgainstTheRealComponents) {
  const auto spec = launch::parse_launch_file(
      fs::path(ETHOARENA_SOURCE_DIR) / "deploy" / "launch" / "sst.yaml", sst_parse_options());
  EXPECT_EQ(spec.name, "sst");
  ASSERT_EQ(spec.components.size(),
            7U);  // with the optional console (`sst run` drops it without --console)
  std::map<std::string, const launch::ComponentSpec*> by_name;
  for (const auto& c : spec.components)
    by_name[c.name] = &c;
  // The run ends with the arena and the observer; the others may die without ending it.
  EXPECT_TRUE(by_name.at("arena")->wait);
  EXPECT_TRUE(by_name.at("observer")->wait);
  EXPECT_TRUE(by_name.at("arena")->required);
  for (const char* optional : {"dog_brain", "owner", "stranger", "toy", "console"}) {
    EXPECT_FALSE(by_name.at(optional)->required) << optional;
    EXPECT_FALSE(by_name.at(optional)->wait) << optional;
  }
  // ${clock} became --clock lockstep for the lock-step clients.
  const auto& brain_args = by_name.at("dog_brain")->args;
  EXPECT_NE(std::find(brain_args.begin(), brain_args.end(), "lockstep"), brain_args.end());
  ASSERT_TRUE(spec.dds_config);
  EXPECT_NE(spec.dds_config->find("deploy/cyclonedds/loopback.xml"), std::string::npos);
}

TEST(SstLaunchFile, UnknownComponentNamesFileLineAndTheComponentsThere) {
  const Error e = launch_error("components:\n  - name: x\n    executable: ethoarena-nonesuch\n");
  EXPECT_EQ(e.category(), ErrorCategory::kValidation);
  const std::string what = e.what();
  EXPECT_NE(what.find("bad.yaml:3:17: validation error: component 'x': binary "
                      "'ethoarena-nonesuch' not found"),
            std::string::npos)
      << what;
  EXPECT_NE(what.find("ethoarena-arena"), std::string::npos) << what;
  EXPECT_NE(what.find("ethoarena-observer"), std::string::npos) << what;
}

TEST(SstLaunchFile, UnknownParameterNamesItsLineAndTheDeclaredOnes) {
  const Error e = launch_error(
      "components:\n  - name: brain\n    executable: ethoarena-dog-brain\n    params:\n"
      "      seed: 1\n      bogus: 2\n");
  const std::string what = e.what();
  EXPECT_NE(what.find("bad.yaml:6:7: validation error: component 'brain' has no parameter 'bogus'"),
            std::string::npos)
      << what;
  EXPECT_NE(what.find("profile"), std::string::npos) << what;
}

TEST(SstLaunchFile, UnknownKeyVariableAndMalformedYamlAreErrors) {
  const std::string key =
      launch_error("components:\n  - name: a\n    executable: ethoarena-arena\n    colour: red\n")
          .what();
  EXPECT_NE(key.find("bad.yaml:4:5"), std::string::npos) << key;
  EXPECT_NE(key.find("unknown key 'colour' in a component (allowed: "), std::string::npos) << key;
  const std::string var = launch_error(
                              "components:\n  - name: a\n    executable: ethoarena-arena\n    "
                              "args: [\"${nope}\"]\n")
                              .what();
  EXPECT_NE(var.find("bad.yaml:4:12"), std::string::npos) << var;
  EXPECT_NE(var.find("variable '${nope}' is not set"), std::string::npos) << var;
  EXPECT_EQ(launch_error("components: [\n").category(), ErrorCategory::kParse);
  EXPECT_NE(std::string(
                launch_error("main: x\ncomponents:\n  - name: a\n    executable: ethoarena-arena\n")
                    .what())
                .find("main component 'x' is not in components"),
            std::string::npos);
}

// The same errors reach the user of `ethoarena sst run`, before anything starts (exit 65).
TEST(SstLaunchFile, SstRunWithABadLaunchFileSaysWhereAndStartsNothing) {
  const TempDir dir;
  std::ofstream(dir.path() / "sst.yaml")
      << "launch: sst\ncomponents:\n  - name: dog_brain\n    executable: ethoarena-dog-brain\n"
         "    params: {seed: \"${seed}\", speed: 3}\n";
  Process run({Bin("ethoarena"), "sst", "run", "--out", (dir.path() / "out").string()},
              {{"ETHOARENA_LAUNCH_DIR", dir.path().string()}, {"ETHOARENA_DOMAIN", "80"}},
              dir.path(), "sst_run");
  const auto st = run.wait(60s);
  ASSERT_TRUE(st);
  EXPECT_EQ(st->code, exit_code_for(ErrorCategory::kValidation)) << run.output();
  EXPECT_NE(run.err().find((dir.path() / "sst.yaml").string() +
                           ":5:31: validation error: component 'dog_brain' has no parameter "
                           "'speed' (known: "),
            std::string::npos)
      << run.err();
  EXPECT_FALSE(fs::exists(dir.path() / "out"));
}

}  // namespace
}  // namespace ethoarena::testing
