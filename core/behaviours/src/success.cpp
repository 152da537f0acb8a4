#include "ethoarena/behaviours/success.hpp"

#include "ethoarena/friq/q_function.hpp"

namespace ethoarena::behaviours {

SuccessReport evaluate_success(const friq::Problem& problem, const friq::RuleBase& rules,
                               std::size_t episodes, std::uint64_t first_seed) {
  const friq::QModel model = friq::make_q_model(problem, rules);
  const auto env = problem.environment();
  const std::int64_t first_action = env->action_space().start;
  SuccessReport report;
  double reward = 0.0, steps = 0.0;
  for (std::size_t e = 0; e < episodes; ++e) {
    friq::Observation s = problem.quantise(env->reset(first_seed + e).observation);
    friq::Info last;
    for (;;) {
      const friq::StepResult step =
          env->step(first_action + static_cast<std::int64_t>(model.best_action(s)));
      reward += step.reward;
      steps += 1.0;
      last = step.info;
      s = problem.quantise(step.observation);
      if (step.terminated || step.truncated) break;
    }
    ++report.episodes;
    if (last["success"] > 0.5) ++report.successes;
    if (last["collision"] > 0.5) ++report.collisions;
  }
  if (episodes > 0) {
    report.mean_reward = reward / static_cast<double>(episodes);
    report.mean_steps = steps / static_cast<double>(episodes);
  }
  return report;
}

}  // namespace ethoarena::behaviours
