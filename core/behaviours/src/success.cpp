#include "ethoarena/behaviours/success.hpp"

#include "ethoarena/friq/learner.hpp"

namespace ethoarena::behaviours {

SuccessReport evaluate_success(const friq::Problem& problem, const friq::RuleBase& rules,
                               std::size_t episodes, std::uint64_t first_seed) {
  SuccessReport report;
  double reward = 0.0, steps = 0.0;
  for (std::size_t e = 0; e < episodes; ++e) {
    const friq::EvaluationResult r = friq::evaluate_greedy(problem, rules, {}, first_seed + e);
    reward += r.reward;
    steps += static_cast<double>(r.steps);
    ++report.episodes;
    const auto verdict = [&](const char* key) {
      const auto it = r.info.find(key);
      return it != r.info.end() && it->second > 0.5;
    };
    if (verdict("success")) ++report.successes;
    if (verdict("collision")) ++report.collisions;
  }
  if (episodes > 0) {
    report.mean_reward = reward / static_cast<double>(episodes);
    report.mean_steps = steps / static_cast<double>(episodes);
  }
  return report;
}

}  // namespace ethoarena::behaviours
