// Bad input: an error naming the file and line, and nothing runs half-configured.
#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>

#include "ethoarena/common/staged_output.hpp"
#include "ethoarena/sst/dog_model.hpp"
#include "sst_test_support.hpp"

namespace ethoarena::sst {
namespace {

namespace fs = std::filesystem;

/// A private copy of scenes/sst in which one rule-base file is replaced.
fs::path scenes_with(const std::string& file, const std::string& from, const std::string& to) {
  const fs::path dir =
      fs::temp_directory_path() / ("sst_bad_" + std::to_string(::getpid()) + "_" +
                                   std::to_string(std::hash<std::string>{}(file + from + to)));
  fs::remove_all(dir);
  fs::copy(testing::scenes(), dir, fs::copy_options::recursive);
  std::string text = read_file(dir / file);
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  text.replace(at, from.size(), to);
  std::ofstream(dir / file) << text;
  return dir;
}

TEST(BadInput, RuleBaseReferringToUnknownVariableNamesFileAndLine) {
  const fs::path dir = scenes_with("rulebases/DogGoesToDoor.fll", "InputVariable: DogMissTheOwner",
                                   "InputVariable: DogMissesTheOwner");
  std::string text = read_file(dir / "rulebases/DogGoesToDoor.fll");
  for (std::size_t p; (p = text.find("DogMissTheOwner is")) != std::string::npos;)
    text.replace(p, 15, "DogMissesTheOwner");
  std::ofstream(dir / "rulebases/DogGoesToDoor.fll") << text;
  try {
    (void)DogModel::load(dir / "dog.model", testing::options().profile, 1);
    FAIL();
  } catch (const Error& e) {
    ASSERT_TRUE(e.where());
    EXPECT_NE(e.where()->file.find("DogGoesToDoor.fll"), std::string::npos) << e.what();
    EXPECT_GT(e.where()->line, 0);
    EXPECT_NE(e.detail().find("DogMissesTheOwner"), std::string::npos) << e.what();
  }
  fs::remove_all(dir);
}

TEST(BadInput, RuleBaseUsingUnknownTermNamesFileAndLine) {
  const fs::path dir =
      scenes_with("rulebases/DogGoesToOwner.fll", "then dgto_next is z", "then dgto_next is zz");
  try {
    (void)DogModel::load(dir / "dog.model", testing::options().profile, 1);
    FAIL();
  } catch (const Error& e) {
    ASSERT_TRUE(e.where());
    EXPECT_NE(e.where()->file.find("DogGoesToOwner.fll"), std::string::npos) << e.what();
    EXPECT_GT(e.where()->line, 0);
  }
  fs::remove_all(dir);
}

TEST(BadInput, ModelWithoutABehaviourComponentIsRejected) {
  const fs::path dir =
      scenes_with("dog.model", "state DogRunsInCircles", "# state DogRunsInCircles");
  EXPECT_THROW((void)DogModel::load(dir / "dog.model", testing::options().profile, 1), Error);
  fs::remove_all(dir);
}

TEST(BadInput, NothingRunsHalfConfigured) {
  RunOptions o = testing::options();
  o.scenario = testing::data() / "bad" / "time_backwards.scenario";
  try {
    InProcessRun run(o);
    FAIL() << "a run was constructed from a bad scenario";
  } catch (const Error& e) {
    EXPECT_NE(e.where()->file.find("time_backwards.scenario"), std::string::npos);
    EXPECT_EQ(e.where()->line, 5);
  }
  o = testing::options();
  o.profile.attachment = 1.5;
  EXPECT_THROW(InProcessRun{o}, Error);
}

}  // namespace
}  // namespace ethoarena::sst
