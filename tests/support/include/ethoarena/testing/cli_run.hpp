#pragma once
// Runs the `ethoarena` binary as a user would (a real process in a working directory) and
// collects its exit code and output: the shared helper of the CLI tests (tests/integration/cli).
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "ethoarena/testing/process.hpp"

namespace ethoarena::testing {

struct CliResult {
  int code = -1;  ///< exit code; -1 when it did not exit (killed, timed out)
  std::string out;
  std::string err;
};

/// `ethoarena ARGS…` in `dir`, waited for up to four minutes (a test failure if longer).
inline CliResult RunEthoarena(std::vector<std::string> args, const std::filesystem::path& dir,
                              const std::string& label = "cli",
                              std::map<std::string, std::string> env = {}) {
  args.insert(args.begin(), Bin("ethoarena"));
  Process p(args, std::move(env), dir, label);
  const auto status = p.wait(std::chrono::seconds(240));
  EXPECT_TRUE(status.has_value()) << "ethoarena did not finish";
  CliResult r;
  if (status && status->exited) r.code = status->code;
  r.out = p.out();
  r.err = p.err();
  return r;
}

/// A file of tests/data.
inline std::string TestData(const std::string& relative) {
  return std::string(ETHOARENA_TEST_DATA_DIR) + "/" + relative;
}

}  // namespace ethoarena::testing
