// One contract, many implementations: every optimised path of FIVE must reproduce the reference
// path (five::reference, argmin alignment) on random rule bases with NaN antecedents
// (equivalence.hpp; friq::QModel runs the same check in tests/unit/friq).
#include "equivalence.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <memory>
#include <string>

#include "ethoarena/five/conclusion_table.hpp"
#include "ethoarena/five/reasoner.hpp"
#include "ethoarena/five/reference.hpp"

namespace ethoarena::five {
namespace {

using testing::Cases;
using testing::Engine;
using testing::ExpectMatchesReference;
using testing::Implementation;
using testing::RandomSpec;
using testing::SameOrBothNaN;

Implementation ReferenceWith(Alignment a, std::string name) {
  return {std::move(name),
          [a](const RandomSpec& s) { return a != Alignment::kFixedResolution || s.uniform; },
          [a](const RuleBase& rb) {
            auto p = std::make_shared<RuleBase>(rb);
            return Engine{[p, a](auto x) { return reference::conclude(*p, x, a); },
                          [p, a](auto x) { return reference::weights(*p, x, a); },
                          [p, a](auto x) { return reference::rule_distances(*p, x, a); }};
          }};
}

Implementation ReasonerWith(Kernel k, Alignment a, std::string name) {
  return {std::move(name),
          [a](const RandomSpec& s) { return a != Alignment::kFixedResolution || s.uniform; },
          [k, a](const RuleBase& rb) {
            auto p = std::make_shared<Reasoner>(rb, ReasonerOptions{a, k});
            return Engine{[p](auto x) { return p->conclude(x); },
                          [p](auto x) { return p->weights(x); },
                          [p](auto x) { return p->rule_distances(x); }};
          }};
}

// The reasoner filled rule by rule (incremental insertion, no rebuild).
Implementation IncrementalReasoner() {
  return {"ReasonerIncremental", [](const RandomSpec&) { return true; },
          [](const RuleBase& rb) {
            RuleBase empty(rb.antecedent_ves(), rb.consequent_ve());
            auto p = std::make_shared<Reasoner>(std::move(empty));
            for (std::size_t k = 0; k < rb.size(); ++k)
              p->add_rule(rb.antecedents(k), rb.consequent(k));
            return Engine{[p](auto x) { return p->conclude(x); },
                          [p](auto x) { return p->weights(x); },
                          [p](auto x) { return p->rule_distances(x); }};
          }};
}

Implementation Table() {
  return {"ConclusionTable", [](const RandomSpec& s) { return s.dims <= 2; },
          [](const RuleBase& rb) {
            auto p = std::make_shared<ConclusionTable>(Reasoner(rb));
            return Engine{[p](auto x) { return p->conclude(x); }, {}, {}};
          }};
}

TEST(FiveKernels, AllVersionsBitIdentical) {
  std::mt19937_64 rng(99);
  const RuleBase rb = testing::random_rule_base(rng, {6, 257, true, false, false, 0.2, 1001});
  const Reasoner base(rb, {Alignment::kAuto, Kernel::kBaseline});
  const Reasoner avx2(rb, {Alignment::kAuto, Kernel::kAvx2});
  const Reasoner avx512(rb, {Alignment::kAuto, Kernel::kAvx512});
  for (int t = 0; t < 200; ++t) {
    const auto x = testing::random_observation(rng, rb);
    const double y = base.conclude(x);
    EXPECT_TRUE(SameOrBothNaN(y, avx2.conclude(x)));
    EXPECT_TRUE(SameOrBothNaN(y, avx512.conclude(x)));
    EXPECT_EQ(base.weights(x), avx512.weights(x));
  }
}

}  // namespace

namespace testing {

std::vector<Implementation> Implementations() {
  return {ReferenceWith(Alignment::kFixedResolution, "ReferenceFixedResolution"),
          ReferenceWith(Alignment::kBisect, "ReferenceBisect"),
          ReasonerWith(Kernel::kBaseline, Alignment::kAuto, "ReasonerBaseline"),
          ReasonerWith(Kernel::kAvx2, Alignment::kAuto, "ReasonerAvx2"),
          ReasonerWith(Kernel::kAvx512, Alignment::kAuto, "ReasonerAvx512"),
          ReasonerWith(Kernel::kAuto, Alignment::kArgmin, "ReasonerArgmin"),
          ReasonerWith(Kernel::kAuto, Alignment::kFixedResolution, "ReasonerFixedResolution"),
          IncrementalReasoner(),
          Table()};
}

}  // namespace testing
}  // namespace ethoarena::five
