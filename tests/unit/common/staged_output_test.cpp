#include "ethoarena/common/staged_output.hpp"

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <random>
#include <set>
#include <stdexcept>
#include <thread>

#include "ethoarena/common/error.hpp"

namespace ethoarena {
namespace {

namespace fs = std::filesystem;

class StagedOutputDirTest : public ::testing::Test {
 protected:
  void SetUp() override {
    cwd_ = fs::current_path();
    root_ = fs::temp_directory_path() /
            ("ethoarena-staged-" + std::to_string(::getpid()) + "-" +
             ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(root_);
    fs::create_directories(root_);
  }
  void TearDown() override {
    fs::current_path(cwd_);
    fs::remove_all(root_);
  }
  [[nodiscard]] std::set<std::string> entries(const fs::path& dir) const {
    std::set<std::string> names;
    for (const auto& e : fs::directory_iterator(dir))
      names.insert(e.path().filename().string());
    return names;
  }
  fs::path cwd_;
  fs::path root_;
};

/// The usage error StagedOutputDir(dir, policy) throws, or "" when it accepts `dir`.
std::string refusal(const fs::path& dir, const OutputPolicy& policy = {}) {
  try {
    StagedOutputDir staged(dir, policy);
    return "";
  } catch (const Error& e) {
    EXPECT_EQ(e.category(), ErrorCategory::kUsage) << e.what();
    return e.what();
  }
}

/// A pid that no process has (a child that has been reaped).
pid_t dead_pid() {
  const pid_t child = ::fork();
  if (child == 0) ::_exit(0);
  int status = 0;
  ::waitpid(child, &status, 0);
  return child;
}

TEST_F(StagedOutputDirTest, CommitMovesFilesIntoPlace) {
  const fs::path out = root_ / "result";
  {
    StagedOutputDir staged(out);
    write_file_atomically(staged.path("a.txt"), "hello");
    EXPECT_FALSE(fs::exists(out));
    staged.commit();
  }
  EXPECT_EQ(read_file(out / "a.txt"), "hello");
  EXPECT_EQ(entries(root_), std::set<std::string>{"result"});
}

TEST_F(StagedOutputDirTest, MarkerNamesTheVerb) {
  const fs::path out = root_ / "result";
  StagedOutputDir staged(out, {.verb = "five plot"});
  staged.commit();
  EXPECT_TRUE(has_output_marker(out));
  EXPECT_NE(read_file(out / kOutputMarker).find("ethoarena five plot"), std::string::npos);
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

TEST_F(StagedOutputDirTest, CommitReplacesPreviousOutput) {
  const fs::path out = root_ / "result";
  {
    StagedOutputDir first(out);
    write_file_atomically(first.path("old.txt"), "old");
    first.commit();
  }
  StagedOutputDir staged(out);
  write_file_atomically(staged.path("new.txt"), "new");
  staged.commit();
  EXPECT_EQ(entries(out), (std::set<std::string>{std::string(kOutputMarker), "new.txt"}));
  EXPECT_EQ(entries(root_), std::set<std::string>{"result"});  // no trash left
}

TEST_F(StagedOutputDirTest, ReplacesAnEmptyDirectory) {
  const fs::path out = root_ / "result";
  fs::create_directories(out);
  StagedOutputDir staged(out);
  write_file_atomically(staged.path("a.txt"), "a");
  staged.commit();
  EXPECT_TRUE(fs::exists(out / "a.txt"));
}

TEST_F(StagedOutputDirTest, RefusesNonEmptyDirectoryWithoutMarkerAndTouchesNothing) {
  const fs::path out = root_ / "mine";
  fs::create_directories(out / "inner");
  write_file_atomically(out / "notes.txt", "x");
  const std::string message = refusal(out);
  EXPECT_NE(message.find(out.string()), std::string::npos) << message;
  EXPECT_NE(message.find("--force"), std::string::npos) << message;
  EXPECT_EQ(entries(root_), std::set<std::string>{"mine"});  // no partial sibling either
  EXPECT_EQ(entries(out), (std::set<std::string>{"inner", "notes.txt"}));
  EXPECT_THROW(check_output_dir(out), Error);
}

TEST_F(StagedOutputDirTest, ForceReplacesDirectoryWithoutMarker) {
  const fs::path out = root_ / "mine";
  fs::create_directories(out);
  write_file_atomically(out / "notes.txt", "x");
  StagedOutputDir staged(out, {.verb = "test", .force = true});
  write_file_atomically(staged.path("a.txt"), "a");
  staged.commit();
  EXPECT_EQ(entries(out), (std::set<std::string>{std::string(kOutputMarker), "a.txt"}));
}

TEST_F(StagedOutputDirTest, RefusesAFileEvenWhenForced) {
  const fs::path file = root_ / "report.json";
  write_file_atomically(file, "{}");
  EXPECT_NE(refusal(file).find("not a directory"), std::string::npos);
  EXPECT_NE(refusal(file, {.force = true}).find("not a directory"), std::string::npos);
  EXPECT_EQ(read_file(file), "{}");
}

TEST_F(StagedOutputDirTest, RefusesTheCurrentDirectoryAndItsParentsWithoutMarker) {
  fs::create_directories(root_ / "p" / "inner");
  write_file_atomically(root_ / "p" / "notes.txt", "x");
  fs::current_path(root_ / "p" / "inner");
  EXPECT_NE(refusal(".").find("the current directory"), std::string::npos);
  EXPECT_NE(refusal("..").find("a parent of the current directory"), std::string::npos);
  EXPECT_NE(refusal("..", {.force = true}).find("a parent"), std::string::npos);
  EXPECT_NE(refusal(root_).find("a parent"), std::string::npos);
  EXPECT_NE(refusal("/").find("root"), std::string::npos);
  EXPECT_EQ(entries(root_ / "p"), (std::set<std::string>{"inner", "notes.txt"}));
  // A new directory below the current one is fine.
  EXPECT_EQ(refusal("out"), "");
}

TEST_F(StagedOutputDirTest, RefusesWhenTheDirectoryFilledWhileTheJobRan) {
  const fs::path out = root_ / "result";
  fs::create_directories(out);
  StagedOutputDir staged(out);
  write_file_atomically(out / "notes.txt", "x");  // the user saved something meanwhile
  EXPECT_THROW(staged.commit(), Error);
  EXPECT_EQ(entries(out), std::set<std::string>{"notes.txt"});
}

TEST_F(StagedOutputDirTest, StaleSiblingsOfDeadRunsAreRemovedLiveOnesKept) {
  const fs::path out = root_ / "result";
  {
    StagedOutputDir first(out);
    first.commit();
  }
  const std::string dead = std::to_string(dead_pid());
  const std::string live = std::to_string(::getppid());
  for (const std::string name : {".result.partial-" + dead, ".result.trash-" + dead,
                                 ".result.partial-" + live, ".other.partial-" + dead}) {
    fs::create_directories(root_ / name);
    write_file_atomically(root_ / name / "f", "x");
  }
  StagedOutputDir staged(out);
  staged.commit();
  EXPECT_EQ(entries(root_),
            (std::set<std::string>{"result", ".result.partial-" + live, ".other.partial-" + dead}));
}

TEST_F(StagedOutputDirTest, TrashOfASwapKilledBetweenItsRenamesIsPutBack) {
  const fs::path out = root_ / "result";
  const fs::path trash = root_ / (".result.trash-" + std::to_string(dead_pid()));
  fs::create_directories(trash);
  write_file_atomically(trash / kOutputMarker, "ethoarena");
  write_file_atomically(trash / "old.txt", "old");
  StagedOutputDir staged(out);
  EXPECT_EQ(read_file(out / "old.txt"), "old");  // back in place before the new one is ready
  staged.commit();
  EXPECT_FALSE(fs::exists(out / "old.txt"));
  EXPECT_EQ(entries(root_), std::set<std::string>{"result"});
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

TEST_F(StagedOutputDirTest, ReadWithLimitRefusesLargerFilesAndDirectories) {
  write_file_atomically(root_ / "big", std::string(1001, 'x'));
  EXPECT_EQ(read_file(root_ / "big", 1001).size(), 1001u);
  try {
    (void)read_file(root_ / "big", 1000);
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.category(), ErrorCategory::kValidation);
    EXPECT_NE(std::string(e.what()).find("1000 bytes"), std::string::npos) << e.what();
  }
  try {
    (void)read_file(root_, 1000);
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.category(), ErrorCategory::kIo);
  }
}

// --- kills during the swap --------------------------------------------------------------------

constexpr int kFiles = 600;

/// Generation `gen` of an output: kFiles files, each holding the generation.
void write_generation(const fs::path& out, int gen, const StagedOutputDir::StepHook& hook = {}) {
  StagedOutputDir staged(out);
  for (int i = 0; i < kFiles; ++i)
    write_file_atomically(staged.path("f" + std::to_string(i)), std::to_string(gen));
  staged.commit(hook);
}

/// The generation `out` holds completely, or -1 when it is absent, incomplete or mixed.
int complete_generation(const fs::path& out) {
  if (!fs::is_directory(out) || !has_output_marker(out)) return -1;
  std::set<std::string> gens;
  int files = 0;
  for (const auto& e : fs::directory_iterator(out)) {
    if (e.path().filename() == kOutputMarker) continue;
    ++files;
    gens.insert(read_file(e.path()));
  }
  if (files != kFiles || gens.size() != 1) return -1;
  return std::stoi(*gens.begin());
}

/// Runs write_generation(out, gen) in a child; `kill_after` (if not negative) microseconds later
/// the child is killed. Returns when the child has ended.
void generation_in_child(const fs::path& out, int gen, const StagedOutputDir::StepHook& hook,
                         int kill_after_us) {
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    try {
      write_generation(out, gen, hook);
    } catch (...) {
      ::_exit(3);
    }
    ::_exit(0);
  }
  if (kill_after_us >= 0) {
    std::this_thread::sleep_for(std::chrono::microseconds(kill_after_us));
    ::kill(child, SIGKILL);
  }
  int status = 0;
  ::waitpid(child, &status, 0);
  ASSERT_FALSE(WIFEXITED(status) && WEXITSTATUS(status) != 0) << "child failed";
}

TEST_F(StagedOutputDirTest, KillBetweenAnyTwoCommitStepsLeavesOldOrNewOutput) {
  const fs::path out = root_ / "result";
  write_generation(out, 0);
  int gen = 0;
  for (const std::string_view kill_at : {"exchanged", "old to trash", "trash removed"}) {
    generation_in_child(
        out, gen + 1,
        [kill_at](std::string_view step) {
          if (step == kill_at) ::raise(SIGKILL);
        },
        -1);
    const int now = complete_generation(out);
    EXPECT_TRUE(now == gen || now == gen + 1) << "killed after '" << kill_at << "': " << now;
    EXPECT_EQ(now, gen + 1) << "the exchange had happened";
    gen = now;
  }
  write_generation(out, gen + 1);  // cleans what the killed runs left
  EXPECT_EQ(complete_generation(out), gen + 1);
  EXPECT_EQ(entries(root_), std::set<std::string>{"result"});
}

TEST_F(StagedOutputDirTest, KillsAtRandomTimesNeverLeaveAMixedOutput) {
  const fs::path out = root_ / "result";
  write_generation(out, 0);
  // How long one generation takes here, to spread the kills over all of it.
  const auto t0 = std::chrono::steady_clock::now();
  generation_in_child(out, 1, {}, -1);
  const auto span_us =
      std::chrono::duration_cast<std::chrono::microseconds>(std::chrono::steady_clock::now() - t0)
          .count();
  int gen = complete_generation(out);
  ASSERT_EQ(gen, 1);
  std::mt19937 random(11);
  std::uniform_int_distribution<long> delay(0, std::max<long>(1, span_us * 5 / 4));
  int replaced = 0;
  for (int i = 0; i < 30; ++i) {
    generation_in_child(out, gen + 1, {}, static_cast<int>(delay(random)));
    const int now = complete_generation(out);
    ASSERT_TRUE(now == gen || now == gen + 1) << "iteration " << i << ": mixed or missing output";
    replaced += now == gen + 1 ? 1 : 0;
    gen = now;
  }
  RecordProperty("replaced", replaced);
  write_generation(out, gen + 1);
  EXPECT_EQ(entries(root_), std::set<std::string>{"result"});
}

}  // namespace
}  // namespace ethoarena
