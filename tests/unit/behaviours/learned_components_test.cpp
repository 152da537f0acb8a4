// The committed learned components (scenes/sst/rulebases/learned/<env>/learned.csv, reduced.csv)
// meet the targets of docs/friq.md, "Learned behaviour components", on 200 seeded test episodes the
// learner never saw; learning and reducing with the documented commands reproduce them bit for bit.
#include <gtest/gtest.h>

#include "behaviours_test_support.hpp"
#include "ethoarena/behaviours/success.hpp"
#include "ethoarena/common/staged_output.hpp"
#include "ethoarena/friq/reduction.hpp"

namespace ethoarena::behaviours {
namespace {

class LearnedComponents : public ::testing::TestWithParam<std::string> {
 protected:
  friq::Problem problem() const { return testing::problem(GetParam()); }
  friq::RuleBase load(const std::string& file) const {
    return friq::load_rule_base((testing::learned_dir() / GetParam() / file).string(), problem());
  }
};

TEST_P(LearnedComponents, ReachTheSuccessCriterionAndKeepItReduced) {
  const friq::Problem p = problem();
  const friq::RuleBase learned = load("learned.csv");
  const friq::RuleBase reduced = load("reduced.csv");
  const SuccessReport full = evaluate_success(p, learned, 200);
  const SuccessReport small = evaluate_success(p, reduced, 200);
  EXPECT_GE(full.rate(), 0.95) << full.successes << "/200";
  EXPECT_EQ(full.collisions, 0u);
  EXPECT_GE(small.rate(), 0.9 * full.rate()) << small.successes << "/200";
  EXPECT_EQ(small.collisions, 0u);
  EXPECT_LE(static_cast<double>(reduced.size()), 0.2 * static_cast<double>(learned.size()))
      << reduced.size() << " of " << learned.size() << " rules";
}

INSTANTIATE_TEST_SUITE_P(Sst, LearnedComponents,
                         ::testing::Values("sst-approach-owner", "sst-fetch-toy",
                                           "sst-wait-at-door"),
                         [](const auto& info) {
                           std::string name;
                           for (const char c : info.param)
                             if (c != '-') name += c;
                           return name;
                         });

// Without learning the goals are not met: the approach at full level runs into the stranger, a
// door component that never changes its level either never waits or never greets.
TEST(LearnedComponentsAreNeeded, ConstantLevelsFailTheGoals) {
  const auto constant = [](const friq::Problem& p, std::size_t best) {
    friq::RuleBase rules = friq::initial_rule_base(p);
    const std::size_t a = p.state_count();
    for (std::size_t k = 0; k < rules.size(); ++k)
      rules.set_q(k, rules.antecedents(k)[a] == p.action.values[best] ? 1.0 : 0.0);
    return rules;
  };
  const friq::Problem approach = testing::problem("sst-approach-owner");
  const SuccessReport full = evaluate_success(approach, constant(approach, 2), 100);
  EXPECT_GT(full.collisions, 5u);
  EXPECT_LT(full.rate(), 0.9);
  const friq::Problem door = testing::problem("sst-wait-at-door");
  EXPECT_LT(evaluate_success(door, constant(door, 0), 50).rate(), 0.2);
  EXPECT_LT(evaluate_success(door, constant(door, 1), 50).rate(), 0.2);
}

TEST(Learning, TheDocumentedCommandReproducesTheCommittedRuleBaseBitForBit) {
  // `ethoarena friq train sst-fetch-toy --out DIR` (seed 0): the preset's own learner settings
  // are the ones the committed base was learned with.
  const friq::Problem p = testing::problem("sst-fetch-toy");
  const friq::LearnerOptions defaults = friq::default_learner_options(p);
  EXPECT_EQ(defaults.update, testing::learner_options().update);
  EXPECT_EQ(defaults.exclude_newest_rule, testing::learner_options().exclude_newest_rule);
  friq::FriqLearner learner(p, defaults);
  const friq::ConstructionResult result = learner.construct();
  const auto file = testing::learned_dir() / "sst-fetch-toy" / "learned.csv";
  EXPECT_EQ(friq::format_rule_base_csv(result.rules, p), read_file(file));
}

TEST(Learning, OneSeedOneRuleBaseAnotherSeedAnother) {
  const friq::Problem p = testing::problem("sst-approach-owner");
  auto options = testing::learner_options();
  options.max_episodes = 25;
  options.stop_on_convergence = false;
  const auto learn = [&](std::uint64_t seed) {
    options.seed = seed;
    friq::FriqLearner learner(p, options);
    return learner.construct().rules;
  };
  const friq::RuleBase a = learn(5);
  EXPECT_EQ(a, learn(5));
  EXPECT_NE(a, learn(6));
}

TEST(Reduction, TheDocumentedCellReductionGivesTheCommittedReducedBase) {
  // `ethoarena friq reduce --rulebase learned.csv --env sst-fetch-toy --strategy cell
  //  --tolerance 3 --episodes 20`.
  const friq::Problem p = testing::problem("sst-fetch-toy");
  const auto dir = testing::learned_dir() / "sst-fetch-toy";
  const friq::RuleBase learned = friq::load_rule_base((dir / "learned.csv").string(), p);
  friq::CellRemovalStrategy cell;
  friq::ReductionOptions options;
  options.tolerance = 3;
  options.episodes = 20;
  const friq::ReductionResult r = friq::reduce_rule_base(p, learned, cell, options);
  EXPECT_EQ(friq::format_rule_base_csv(r.rules, p), read_file(dir / "reduced.csv"));
  EXPECT_LT(r.evaluations.size(), learned.size());  // fewer evaluations than one per rule
}

}  // namespace
}  // namespace ethoarena::behaviours
