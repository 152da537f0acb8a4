#include "ethoarena/common/spawn.hpp"

#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "ethoarena/common/error.hpp"
#include "ethoarena/testing/process.hpp"

namespace ethoarena {
namespace {

namespace fs = std::filesystem;

int WaitFor(pid_t pid) {
  int status = 0;
  EXPECT_EQ(::waitpid(pid, &status, 0), pid);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::string Read(const fs::path& p) {
  std::ifstream in(p);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

SpawnDef Shell(const std::string& script) {
  return {.argv = {"/bin/sh", "-c", script}, .env = current_environment()};
}

TEST(Spawn, OutputAndErrorGoToOneFileOrTwoAndTheEnvironmentIsTheGivenOne) {
  testing::TempDir dir;
  SpawnDef both = Shell("echo out; echo err >&2; echo \"$ETHOARENA_SPAWN_TEST\"");
  both.env["ETHOARENA_SPAWN_TEST"] = "given";
  both.output = dir.path() / "both.log";
  EXPECT_EQ(WaitFor(spawn(both)), 0);
  EXPECT_EQ(Read(dir.path() / "both.log"), "out\nerr\ngiven\n");

  SpawnDef split = Shell("echo out; echo err >&2; exit 3");
  split.output = dir.path() / "out.log";
  split.error_output = dir.path() / "err.log";
  EXPECT_EQ(WaitFor(spawn(split)), 3);
  EXPECT_EQ(Read(dir.path() / "out.log"), "out\n");
  EXPECT_EQ(Read(dir.path() / "err.log"), "err\n");

  split.append = true;  // a restarted component's log keeps what its first start wrote
  EXPECT_EQ(WaitFor(spawn(split)), 3);
  EXPECT_EQ(Read(dir.path() / "out.log"), "out\nout\n");
}

TEST(Spawn, TheChildHoldsNoDescriptorOfTheParentAboveStderr) {
  // Not close-on-exec, as Cyclone's sockets are not.
  const int fd = ::open("/dev/null", O_RDONLY);
  ASSERT_GE(fd, 3);
  testing::TempDir dir;
  SpawnDef def =
      Shell("test -e /proc/self/fd/" + std::to_string(fd) + " && echo held || echo closed");
  def.output = dir.path() / "fd.log";
  EXPECT_EQ(WaitFor(spawn(def)), 0);
  ::close(fd);
  EXPECT_EQ(Read(dir.path() / "fd.log"), "closed\n");
}

TEST(Spawn, TheChildStartsWithTermAndIntAtTheirDefaultsAndNothingBlocked) {
  sigset_t term;
  sigemptyset(&term);
  sigaddset(&term, SIGTERM);
  sigset_t old;
  ASSERT_EQ(::pthread_sigmask(SIG_BLOCK, &term, &old), 0);
  struct sigaction ignore {};
  ignore.sa_handler = SIG_IGN;
  struct sigaction old_int {};
  ASSERT_EQ(::sigaction(SIGINT, &ignore, &old_int), 0);
  testing::TempDir dir;
  // SigBlk and SigIgn of /proc/<pid>/status are hex masks; bit n-1 is signal n.
  SpawnDef def = Shell("grep -E '^Sig(Blk|Ign)' /proc/self/status");
  def.output = dir.path() / "sig.log";
  const pid_t pid = spawn(def);
  ::sigaction(SIGINT, &old_int, nullptr);
  ::pthread_sigmask(SIG_SETMASK, &old, nullptr);
  EXPECT_EQ(WaitFor(pid), 0);
  std::istringstream lines(Read(dir.path() / "sig.log"));
  std::string line;
  int seen = 0;
  while (std::getline(lines, line)) {
    const unsigned long long mask = std::stoull(line.substr(line.find(':') + 1), nullptr, 16);
    EXPECT_EQ(mask & (1ULL << (SIGTERM - 1)), 0U) << line;
    EXPECT_EQ(mask & (1ULL << (SIGINT - 1)), 0U) << line;
    ++seen;
  }
  EXPECT_EQ(seen, 2);
}

TEST(Spawn, AnOwnProcessGroupOnRequest) {
  testing::TempDir dir;
  SpawnDef def = Shell("cut -d' ' -f5 /proc/$$/stat");
  def.output = dir.path() / "pgid.log";
  def.own_process_group = true;
  const pid_t pid = spawn(def);
  EXPECT_EQ(WaitFor(pid), 0);
  EXPECT_EQ(std::stol(Read(dir.path() / "pgid.log")), pid);
}

TEST(Spawn, AProgramThatCannotStartIsAnErrorNamingIt) {
  try {
    (void)spawn({.argv = {"/nonexistent/ethoarena-nothing"}, .env = current_environment()});
    ADD_FAILURE() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.category(), ErrorCategory::kRuntime);
    EXPECT_NE(e.detail().find("cannot start /nonexistent/ethoarena-nothing"), std::string::npos)
        << e.detail();
  }
  EXPECT_THROW((void)spawn({}), Error);
}

}  // namespace
}  // namespace ethoarena
