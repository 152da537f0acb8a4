// friq::QModel is one more implementation of FIVE's contract: it must reproduce the reference path
// on the random rule bases of tests/unit/five/equivalence.hpp (last dimension = the action).
#include <gtest/gtest.h>

#include <memory>
#include <string>
#include <tuple>
#include <vector>

#include "../five/equivalence.hpp"
#include "ethoarena/friq/q_model.hpp"

namespace ethoarena::five {
namespace {

using friq::QModel;
using friq::QModelOptions;
using testing::Cases;
using testing::Engine;
using testing::ExpectMatchesReference;
using testing::Implementation;
using testing::RandomSpec;

// QModel: the last dimension is the action (singleton consequents, finite VEs only).
Implementation QModelWith(std::size_t cache_bytes, std::string name,
                          Kernel kernel = Kernel::kAuto) {
  return {std::move(name),
          [](const RandomSpec& s) { return !s.consequent_ve && !s.infinite && s.dims >= 2; },
          [cache_bytes, kernel](const RuleBase& rb) {
            std::vector<VagueEnvironment> states(rb.antecedent_ves().begin(),
                                                 rb.antecedent_ves().end() - 1);
            const auto& ave = rb.antecedent_ves().back();
            // A few actions on the action universe, so best_action's cache path runs too.
            std::vector<double> acts = {ave.universe().front(),
                                        ave.universe()[ave.universe().size() / 3],
                                        ave.universe().back()};
            QModelOptions o;
            o.weight_cache_bytes = cache_bytes;
            o.kernel = kernel;
            auto q = std::make_shared<QModel>(states, ave, acts, o);
            const std::size_t m = rb.dims() - 1;
            for (std::size_t k = 0; k < rb.size(); ++k) {
              const auto a = rb.antecedents(k);
              q->add_rule(a.first(m), a[m], rb.consequent(k));
            }
            return Engine{[q, m](auto x) { return q->evaluate(x.first(m), x[m]); },
                          [q, m](auto x) { return q->weights(x.first(m), x[m]); },
                          {}};
          }};
}

}  // namespace

namespace testing {

std::vector<Implementation> Implementations() {
  return {QModelWith(0, "QModelCold"), QModelWith(std::size_t{1} << 24, "QModelCached"),
          QModelWith(0, "QModelBaselineKernel", Kernel::kBaseline)};
}

}  // namespace testing
}  // namespace ethoarena::five
