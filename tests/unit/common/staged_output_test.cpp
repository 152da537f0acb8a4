#include "ethoarena/common/staged_output.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <stdexcept>

#include "ethoarena/common/error.hpp"

namespace ethoarena {
namespace {

namespace fs = std::filesystem;

class StagedOutputDirTest : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::temp_directory_path() /
            ("ethoarena-staged-" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(root_);
    fs::create_directories(root_);
  }
  void TearDown() override { fs::remove_all(root_); }
  fs::path root_;
};

TEST_F(StagedOutputDirTest, CommitMovesFilesIntoPlace) {
  const fs::path out = root_ / "result";
  {
    StagedOutputDir staged(out);
    write_file_atomically(staged.path("a.txt"), "hello");
    EXPECT_FALSE(fs::exists(out));
    staged.commit();
  }
  EXPECT_EQ(read_file(out / "a.txt"), "hello");
  EXPECT_EQ(std::distance(fs::directory_iterator(root_), fs::directory_iterator{}), 1);
}

TEST_F(StagedOutputDirTest, FailureLeavesNoPartialDirectory) {
  const fs::path out = root_ / "result";
  try {
    StagedOutputDir staged(out);
    write_file_atomically(staged.path("a.txt"), "half");
    throw std::runtime_error("job failed");
  } catch (const std::runtime_error&) {
  }
  EXPECT_FALSE(fs::exists(out));
  EXPECT_TRUE(fs::is_empty(root_));
}

TEST_F(StagedOutputDirTest, CommitReplacesPreviousResult) {
  const fs::path out = root_ / "result";
  fs::create_directories(out);
  write_file_atomically(out / "old.txt", "old");
  StagedOutputDir staged(out);
  write_file_atomically(staged.path("new.txt"), "new");
  staged.commit();
  EXPECT_FALSE(fs::exists(out / "old.txt"));
  EXPECT_TRUE(fs::exists(out / "new.txt"));
}

TEST_F(StagedOutputDirTest, ReadMissingFileNamesIt) {
  try {
    (void)read_file(root_ / "missing.txt");
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_EQ(e.category(), ErrorCategory::kIo);
    EXPECT_NE(std::string(e.what()).find("missing.txt"), std::string::npos);
  }
}

}  // namespace
}  // namespace ethoarena
