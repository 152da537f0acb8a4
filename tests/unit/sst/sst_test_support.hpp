#pragma once
// Shared by the sst tests: paths to the scenes and test data, and cached runs of the standard test
// (a run takes a fraction of a second; the cache keeps the sanitizer build fast).
#include <gtest/gtest.h>

#include <filesystem>
#include <map>
#include <mutex>
#include <tuple>

#include "ethoarena/common/error.hpp"
#include "ethoarena/sst/in_process_run.hpp"
#include "ethoarena/testing/sanitized.hpp"

namespace ethoarena::sst::testing {

using ethoarena::testing::kSanitizedBuild;  // ethoarena/testing/sanitized.hpp

inline std::filesystem::path scenes() {
  return std::filesystem::path(ETHOARENA_SOURCE_DIR) / "scenes" / "sst";
}
inline std::filesystem::path data() {
  return std::filesystem::path(ETHOARENA_TEST_DATA_DIR) / "sst";
}

inline RunOptions options(const std::string& profile = "typical", std::uint64_t seed = 1,
                          const std::string& model = "dog.model") {
  RunOptions o;
  o.scenario = scenes() / "standard.scenario";
  o.model = scenes() / model;
  o.profile = Profile::load(scenes() / "profiles" / (profile + ".profile"));
  o.room_file = (scenes() / "room.scene").string();
  o.room = Room::load(o.room_file);
  o.seed = seed;
  return o;
}

/// The standard test with a profile, seed and dog model (a file in scenes/sst), run once per
/// process.
inline const RunResult& standard_run(const std::string& profile = "typical", std::uint64_t seed = 1,
                                     const std::string& model = "dog.model") {
  static std::mutex mutex;
  static std::map<std::tuple<std::string, std::uint64_t, std::string>, RunResult> cache;
  const std::lock_guard lock(mutex);
  const auto key = std::tuple{profile, seed, model};
  if (auto it = cache.find(key); it != cache.end()) return it->second;
  InProcessRun run(options(profile, seed, model));
  return cache.emplace(key, run.run()).first->second;
}

/// Expects parse(text) to throw an ethoarena::Error located at line:column (column 0: the line).
template <class Parse>
void expect_error_at(Parse&& parse, const std::string& text, int line, int column) {
  try {
    (void)parse(text);
    ADD_FAILURE() << "no error for: " << text;
  } catch (const Error& e) {
    ASSERT_TRUE(e.where().has_value()) << e.what();
    EXPECT_EQ(e.where()->line, line) << e.what();
    EXPECT_EQ(e.where()->column, column) << e.what();
  }
}

inline const EpisodeSummary& episode(const RunResult& r, int n) {
  for (const auto& e : r.episodes) {
    if (e.episode == n) return e;
  }
  throw std::out_of_range("no such episode");
}

}  // namespace ethoarena::sst::testing
