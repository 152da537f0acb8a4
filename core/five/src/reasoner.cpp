#include "ethoarena/five/reasoner.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

#include "conclusion.hpp"
#include "ethoarena/common/error.hpp"

namespace ethoarena::five {

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr std::uint32_t kDontCare = std::numeric_limits<std::uint32_t>::max();
}  // namespace

struct Reasoner::Impl {
  RuleBase rb;
  ReasonerOptions options;
  kernels::Isa isa;
  kernels::Power power;
  bool any_infinite = false;
  std::vector<std::vector<double>> ve_cache;          // [dim][rule]: VE value, NaN = don't care
  std::vector<std::vector<std::uint32_t>> idx_cache;  // [dim][rule]: aligned index (Inf-VE dims)
  std::vector<double> values;                         // singleton b or consequent vague position
  std::size_t negative_values = 0;
  mutable std::vector<double> acc;
  mutable std::vector<double> scratch;

  Impl(RuleBase r, ReasonerOptions o)
      : rb(std::move(r)),
        options(o),
        isa(kernels::isa_for(o.kernel)),
        power(kernels::Power::of(rb.lambda())) {
    const std::size_t m = rb.dims();
    for (std::size_t i = 0; i < m; ++i)
      any_infinite = any_infinite || rb.antecedent_ve(i).is_infinite();
    ve_cache.resize(m);
    idx_cache.resize(m);
    for (std::size_t k = 0; k < rb.size(); ++k)
      cache_rule(k);
  }

  void cache_rule(std::size_t k) {
    const auto a = rb.antecedents(k);
    for (std::size_t i = 0; i < rb.dims(); ++i) {
      const auto& ve = rb.antecedent_ve(i);
      if (std::isnan(a[i])) {
        ve_cache[i].push_back(kNaN);
        idx_cache[i].push_back(kDontCare);
      } else {
        const std::size_t j = ve.universe().align(a[i], Alignment::kArgmin);
        ve_cache[i].push_back(ve.values()[j]);
        idx_cache[i].push_back(static_cast<std::uint32_t>(j));
      }
    }
    values.push_back(consequent_value(k));
    if (is_negative_position(values.back())) ++negative_values;
  }

  // A negative vague position of a consequent (Inf-flag consequent VE) needs the general path;
  // negative singleton consequents are ordinary values.
  [[nodiscard]] bool is_negative_position(double v) const noexcept {
    return rb.consequent_ve().has_value() && v < 0;
  }

  [[nodiscard]] double consequent_value(std::size_t k) const {
    const auto& cve = rb.consequent_ve();
    return cve ? cve->vague_position(rb.consequent(k)) : rb.consequent(k);
  }

  // Squared rule distances into acc (finite antecedent VEs only).
  void squared(std::span<const double> x) const {
    const std::size_t n = rb.size();
    acc.assign(n, 0.0);
    for (std::size_t i = 0; i < rb.dims(); ++i) {
      if (std::isnan(x[i])) continue;
      const auto& ve = rb.antecedent_ve(i);
      const double o = ve.values()[ve.universe().align_unchecked(x[i], options.alignment)];
      kernels::accumulate_squares(isa, acc.data(), ve_cache[i].data(), o, n);
    }
  }

  // General path (Inf-flag VEs): signed rule distances, as the reference.
  void distances_general(std::span<const double> x, std::vector<double>& rd) const {
    const std::size_t m = rb.dims();
    std::vector<std::uint32_t> ox(m, kDontCare);
    for (std::size_t i = 0; i < m; ++i) {
      if (!std::isnan(x[i])) {
        ox[i] = static_cast<std::uint32_t>(
            rb.antecedent_ve(i).universe().align_unchecked(x[i], options.alignment));
      }
    }
    rd.resize(rb.size());
    std::vector<double> d(m);
    for (std::size_t k = 0; k < rb.size(); ++k) {
      for (std::size_t i = 0; i < m; ++i) {
        const auto j = idx_cache[i][k];
        d[i] = (j == kDontCare || ox[i] == kDontCare)
                   ? 0.0
                   : rb.antecedent_ve(i).distance_between(j, ox[i]);
      }
      rd[k] = detail::combine_dimension_distances(d);
    }
  }

  [[nodiscard]] double conclude(std::span<const double> x) const {
    rb.check_observation(x);
    const auto& cve = rb.consequent_ve();
    if (any_infinite || negative_values > 0) {
      distances_general(x, scratch);
      return detail::conclude_from_distances(rb, scratch);
    }
    squared(x);
    const auto s = kernels::shepard(isa, acc.data(), values.data(), rb.size(), power);
    double y = kNaN;
    if (s.hits > 0) {
      y = s.hit_sum / s.hits;
    } else if (s.den != 0 && !std::isnan(s.den)) {
      y = s.num / s.den;
    } else {
      return kNaN;
    }
    return cve ? detail::consequent_value(*cve, y) : y;
  }

  void weights(std::span<const double> x, std::span<double> out) const {
    rb.check_observation(x);
    if (out.size() != rb.size()) {
      throw Error(ErrorCategory::kValidation, "weights: output buffer has the wrong size");
    }
    if (any_infinite) {
      distances_general(x, scratch);
      detail::weights_from_distances(scratch, rb.lambda(), out);
      return;
    }
    squared(x);
    kernels::normalised_weights(isa, acc.data(), out.data(), rb.size(), power);
  }
};

Reasoner::Reasoner(RuleBase rule_base, ReasonerOptions options)
    : impl_(std::make_unique<Impl>(std::move(rule_base), options)) {}
Reasoner::Reasoner(const Reasoner& other) : impl_(std::make_unique<Impl>(*other.impl_)) {}
Reasoner& Reasoner::operator=(const Reasoner& other) {
  if (this != &other) impl_ = std::make_unique<Impl>(*other.impl_);
  return *this;
}
Reasoner::Reasoner(Reasoner&&) noexcept = default;
Reasoner& Reasoner::operator=(Reasoner&&) noexcept = default;
Reasoner::~Reasoner() = default;

double Reasoner::conclude(std::span<const double> x) const {
  return impl_->conclude(x);
}

std::vector<double> Reasoner::weights(std::span<const double> x) const {
  std::vector<double> w(size());
  impl_->weights(x, w);
  return w;
}

void Reasoner::weights(std::span<const double> x, std::span<double> out) const {
  impl_->weights(x, out);
}

std::vector<double> Reasoner::rule_distances(std::span<const double> x) const {
  impl_->rb.check_observation(x);
  std::vector<double> rd;
  if (impl_->any_infinite) {
    impl_->distances_general(x, rd);
    return rd;
  }
  impl_->squared(x);
  rd.resize(size());
  for (std::size_t k = 0; k < rd.size(); ++k)
    rd[k] = std::sqrt(impl_->acc[k]);
  return rd;
}

std::size_t Reasoner::add_rule(std::span<const double> antecedents, double consequent) {
  const std::size_t k = impl_->rb.add_rule(antecedents, consequent);
  impl_->cache_rule(k);
  return k;
}

void Reasoner::set_consequent(std::size_t k, double consequent) {
  impl_->rb.set_consequent(k, consequent);
  if (impl_->is_negative_position(impl_->values[k])) --impl_->negative_values;
  impl_->values[k] = impl_->consequent_value(k);
  if (impl_->is_negative_position(impl_->values[k])) ++impl_->negative_values;
}

const RuleBase& Reasoner::rule_base() const noexcept {
  return impl_->rb;
}
const char* Reasoner::kernel_name() const noexcept {
  return kernels::isa_name(impl_->isa);
}

}  // namespace ethoarena::five
