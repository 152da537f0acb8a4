// Uses the installed ethoarena libraries: the FIVE conclusion of a one-input FLL rule base at x,
// and, given a cart-pole rule base, one greedy FRIQ episode on the reference cart-pole.
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <vector>

#include "ethoarena/five/linguistic.hpp"
#include "ethoarena/friq/learner.hpp"
#include "ethoarena/friq/registry.hpp"
#include "ethoarena/friq/rule_base.hpp"

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: %s RULES.fll X [CARTPOLE_RULEBASE]\n", argv[0]);
    return 2;
  }
  try {
    const auto rules = ethoarena::five::load_fll(argv[1]);
    const std::vector<double> x{std::strtod(argv[2], nullptr)};
    std::printf("y(%s) = %.6g\n", argv[2], rules.compile(0).conclude(x));
    if (argc > 3) {
      const auto problem = ethoarena::friq::make_problem("cartpole");
      const auto base = ethoarena::friq::load_rule_base(argv[3], problem);
      const auto r = ethoarena::friq::evaluate_greedy(problem, base);
      std::printf("cartpole: %zu steps, reward %.4f with %zu rules\n", r.steps, r.reward,
                  base.size());
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 65;
  }
  return 0;
}
