// `friq export`'s conversion: the policy FLL loads as an automaton transition, agrees with the
// learned greedy policy at every grid point, reads as rules with the grid's names, and is what the
// committed scenes/sst/rulebases/learned/*.fll hold.
#include "ethoarena/behaviours/policy_export.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "behaviours_test_support.hpp"
#include "ethoarena/automaton/five_transition.hpp"
#include "ethoarena/common/error.hpp"
#include "ethoarena/common/staged_output.hpp"
#include "ethoarena/friq/q_function.hpp"

namespace ethoarena::behaviours {
namespace {

struct Component {
  std::string env;
  std::string fll;
};

class PolicyExport : public ::testing::TestWithParam<Component> {
 protected:
  friq::Problem problem() const { return testing::problem(GetParam().env); }
  friq::RuleBase reduced() const {
    return friq::load_rule_base((testing::learned_dir() / GetParam().env / "reduced.csv").string(),
                                problem());
  }
};

TEST_P(PolicyExport, TheAutomatonLoadsItAndItAgreesWithTheGreedyPolicyOnTheGrid) {
  const friq::Problem p = problem();
  const friq::RuleBase rules = reduced();
  const auto policy = policy_rule_base(p, rules);
  const std::string text = policy_fll(policy, "test");
  const auto file = std::filesystem::path(::testing::TempDir()) / (GetParam().fll + ".fll");
  write_file_atomically(file, text);
  const auto transition = automaton::load_five_transition(file);
  EXPECT_EQ(automaton::output_name(*transition), GetParam().fll);
  ASSERT_EQ(transition->inputs().size(), p.state_count());
  for (std::size_t d = 0; d < p.state_count(); ++d)
    EXPECT_EQ(transition->inputs()[d].name, p.states[d].name);
  // Every grid point: the conclusion is nearest to the learned greedy level there.
  const friq::QModel q = friq::make_q_model(p, rules);
  std::vector<std::size_t> index(p.state_count(), 0);
  std::size_t points = 0;
  for (;;) {
    std::vector<double> x(p.state_count());
    for (std::size_t d = 0; d < x.size(); ++d)
      x[d] = p.states[d].values[index[d]];
    const double y = transition->evaluate(x);
    const auto& levels = p.action.values;
    std::size_t nearest = 0;
    for (std::size_t i = 1; i < levels.size(); ++i)
      if (std::abs(levels[i] - y) < std::abs(levels[nearest] - y)) nearest = i;
    EXPECT_EQ(nearest, q.best_action(x)) << "grid point " << points;
    ++points;
    std::size_t d = 0;
    while (d < index.size() && ++index[d] == p.states[d].values.size())
      index[d++] = 0;
    if (d == index.size()) break;
  }
  EXPECT_GT(points, 10u);
  EXPECT_LT(policy.rules.size(), points);  // the widened and pruned policy is shorter
}

TEST_P(PolicyExport, TheCommittedComponentIsWhatExportWrites) {
  const auto policy = policy_rule_base(problem(), reduced());
  const std::string committed = read_file(testing::learned_dir() / (GetParam().fll + ".fll"));
  const std::string body = five::to_fll(policy);
  ASSERT_GE(committed.size(), body.size());
  EXPECT_EQ(committed.substr(committed.size() - body.size()), body);
  EXPECT_EQ(read_file(testing::learned_dir() / GetParam().env / "rules.txt"),
            readable_rules(policy));
  const std::string svg = policy_svg(policy);
  EXPECT_NE(svg.find("<svg"), std::string::npos);
  for (const auto& t : policy.inputs.front().terms)
    EXPECT_NE(svg.find(policy.inputs.front().name + " is " + t.name), std::string::npos);
}

INSTANTIATE_TEST_SUITE_P(Sst, PolicyExport,
                         ::testing::Values(Component{"sst-approach-owner", "DogGoesToOwner"},
                                           Component{"sst-fetch-toy", "DogGoesToToy"},
                                           Component{"sst-wait-at-door", "DogGoesToDoor"}),
                         [](const auto& info) { return info.param.fll; });

TEST(PolicyExportRules, TheFetchPrincipleReadsAsTwoRules) {
  // The ethologist's goal implies it: without the toy go for it, with it go to the partner.
  const friq::Problem p = testing::problem("sst-fetch-toy");
  const auto rules =
      friq::load_rule_base((testing::learned_dir() / "sst-fetch-toy" / "reduced.csv").string(), p);
  EXPECT_EQ(readable_rules(policy_rule_base(p, rules)),
            "IF DogHoldsToy is No THEN DogGoesToToy is Full\n"
            "IF DogHoldsToy is Yes THEN DogGoesToToy is Zero\n");
}

TEST(PolicyExportColumns, TheHeaderNamesTheEnvironment) {
  testing::problem("sst-fetch-toy");
  EXPECT_EQ(
      problem_for_columns("DogHoldsToy,DogToToyDistance,OwnerToDogDistance,DogGoesToToy,q").name,
      "sst-fetch-toy");
  EXPECT_THROW((void)problem_for_columns("s1,s2,s3,s4,a,q"), Error);  // cartpole and cartpole-v1
  EXPECT_THROW((void)problem_for_columns("x,y,q"), Error);
  EXPECT_THROW((void)problem_for_columns(""), Error);
  EXPECT_THROW((void)policy_rule_base(testing::problem("sst-fetch-toy"), friq::RuleBase(4)), Error);
}

}  // namespace
}  // namespace ethoarena::behaviours
