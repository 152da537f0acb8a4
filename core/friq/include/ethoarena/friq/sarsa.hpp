#pragma once
/// @file
/// The discrete SARSA baseline: J. A. Martin H.'s table method (docs/friq.md). A problem with a
/// TableBaseline (cart-pole) brings its own state list: for cart-pole Martin's 108 states (x in
/// {-1, 1}, x_dot in {-1, 0, 1}, 9 angles from -12 to 12 degrees, theta_dot in {-1, 1}), his
/// quantiser (sign of x, x_dot and theta_dot, then the nearest list entry in Euclidean distance,
/// first on ties) and his start state [0, 0, 0, 0.01]; other problems use their FRIQ grids with the
/// same nearest-entry quantiser. Q starts at 0; the update has no terminal special case; greedy
/// ties go to the first action.

#include <cstdint>
#include <optional>
#include <vector>

#include "ethoarena/friq/learner.hpp"
#include "ethoarena/friq/problem.hpp"

namespace ethoarena::friq {

struct SarsaOptions {
  double alpha = 0.3;
  double gamma = 1.0;
  double epsilon = 0.0;  ///< Martin's demo uses 0.001 (decaying by 0.99); 0 = greedy
  std::size_t max_episodes = 2000;
  std::uint64_t seed = 0;
  bool stop_at_first_success = true;  ///< stop after the first successful episode (below)
  /// Problems with a TableBaseline: Martin's start (cart-pole [0, 0, 0, 0.01]) or FRIQ's
  /// ([1, 0, 0, 0]).
  bool martin_start = true;
};

struct SarsaResult {
  std::vector<EpisodeRecord> episodes;       ///< `rules` holds the table size (states x actions)
  /// 1-based episode of the first success: for Success::kSurviveTimeLimit the first episode that
  /// lasts max_steps, for Success::kReachGoal the first that reaches the goal (terminates).
  std::optional<std::size_t> first_success;
  std::size_t states = 0;
  std::size_t actions = 0;
  std::vector<double> q;  ///< states x actions, row-major
};

[[nodiscard]] SarsaResult run_discrete_sarsa(const Problem& problem,
                                             const SarsaOptions& options = {});

}  // namespace ethoarena::friq
