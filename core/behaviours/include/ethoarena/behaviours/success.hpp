#pragma once
/// @file
/// The success criterion of a learned behaviour (docs/friq.md, "Learned behaviour components"):
/// greedy episodes (learning off) with a frozen rule base on seeds the learner never saw, judged by
/// the environment's own verdict in the last step's info ("success", "collision").

#include <cstddef>
#include <cstdint>

#include "ethoarena/friq/problem.hpp"
#include "ethoarena/friq/rule_base.hpp"

namespace ethoarena::behaviours {

/// First seed of the test episodes (training uses seeds 1 .. max_episodes).
inline constexpr std::uint64_t kTestSeeds = 1'000'000;

struct SuccessReport {
  std::size_t episodes = 0;
  std::size_t successes = 0;
  std::size_t collisions = 0;
  double mean_reward = 0.0;
  double mean_steps = 0.0;
  [[nodiscard]] double rate() const noexcept {
    return episodes == 0 ? 0.0 : static_cast<double>(successes) / static_cast<double>(episodes);
  }
};

/// `episodes` greedy episodes of `problem` with `rules`, seeds first_seed, first_seed + 1, ….
[[nodiscard]] SuccessReport evaluate_success(const friq::Problem& problem,
                                             const friq::RuleBase& rules, std::size_t episodes,
                                             std::uint64_t first_seed = kTestSeeds);

}  // namespace ethoarena::behaviours
