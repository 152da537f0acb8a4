#include "ethoarena/five/q_model.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <string>
#include <unordered_map>

#include "ethoarena/common/error.hpp"
#include "fmt/format.h"
#include "isa.hpp"
#include "kernels.hpp"

namespace ethoarena::five {

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr std::uint32_t kDontCare = std::numeric_limits<std::uint32_t>::max();

bool same(double a, double b) {
  return a == b || (std::isnan(a) && std::isnan(b));
}
}  // namespace

struct QModel::Impl {
  std::vector<VagueEnvironment> state_ves;
  VagueEnvironment action_ve;
  std::vector<double> actions;
  QModelOptions options;
  detail::Power power;
  detail::Isa isa;
  std::vector<double> action_ve_values;  // VE value of every entry of `actions`

  std::vector<double> raw_states;                // row-major rule states (m per rule)
  std::vector<double> raw_actions;               // rule actions
  std::vector<std::vector<double>> state_cache;  // [dim][rule] VE values, NaN = don't care
  std::vector<double> action_cache;              // [rule] VE value, NaN = don't care
  std::vector<double> q;

  // Per quantised state (aligned indices): unnormalised weights per action (hit masks for exact
  // hits) and their denominators (sum of weights or the number of hits).
  struct Entry {
    std::vector<double> w;                        // actions x rules
    std::vector<double> den;                      // per action
    std::vector<char> hit;                        // per action
    std::vector<double> q_values;                 // last action values computed from this entry
    std::uint64_t q_version = ~std::uint64_t{0};  // q_version_ they belong to
  };
  std::uint64_t q_version = 0;  // bumped by every q change; entries' q_values are then stale
  mutable std::unordered_map<std::string, Entry> cache;
  mutable std::size_t cache_bytes = 0;
  mutable std::vector<double> base;
  mutable std::vector<double> x2;

  Impl(std::vector<VagueEnvironment> s, VagueEnvironment a, std::vector<double> acts,
       QModelOptions o)
      : state_ves(std::move(s)),
        action_ve(std::move(a)),
        actions(std::move(acts)),
        options(o),
        power(detail::Power::of(o.lambda ? *o.lambda : double(state_ves.size() + 1))),
        isa(detail::isa_for(o.kernel)) {
    if (state_ves.empty()) throw Error(ErrorCategory::kValidation, "QModel: no state dimensions");
    if (o.lambda && (!(*o.lambda > 0) || !std::isfinite(*o.lambda))) {
      throw Error(ErrorCategory::kValidation, "QModel: lambda must be > 0");
    }
    for (const auto& ve : state_ves) {
      if (ve.is_infinite()) {
        throw Error(ErrorCategory::kValidation,
                    "QModel: state VEs must be finite (no Inf scaling)");
      }
    }
    if (action_ve.is_infinite()) {
      throw Error(ErrorCategory::kValidation, "QModel: the action VE must be finite");
    }
    if (actions.empty()) throw Error(ErrorCategory::kValidation, "QModel: no actions");
    for (const double av : actions)
      action_ve_values.push_back(action_value(av));
    state_cache.resize(state_ves.size());
  }

  [[nodiscard]] std::size_t m() const noexcept { return state_ves.size(); }
  [[nodiscard]] std::size_t n() const noexcept { return q.size(); }

  [[nodiscard]] double action_value(double a) const {
    if (std::isnan(a)) return kNaN;
    return action_ve.values()[action_ve.universe().align(a, options.alignment)];
  }

  void check_state(std::span<const double> s) const {
    if (s.size() != m()) {
      throw Error(ErrorCategory::kValidation,
                  fmt::format("state has {} values, the model {} state dimensions", s.size(), m()));
    }
    for (std::size_t i = 0; i < m(); ++i) {
      if (!std::isnan(s[i]) && !state_ves[i].universe().contains(s[i])) {
        throw Error(ErrorCategory::kNumeric,
                    fmt::format("state {} = {} is outside its universe [{}, {}]", i + 1, s[i],
                                state_ves[i].universe().front(), state_ves[i].universe().back()));
      }
    }
  }

  // Aligned indices of the state: the weight-cache key (results depend only on them).
  std::string state_key(std::span<const double> s) const {
    check_state(s);
    std::string key(m() * sizeof(std::uint32_t), '\0');
    for (std::size_t i = 0; i < m(); ++i) {
      std::uint32_t j = kDontCare;
      if (!std::isnan(s[i])) {
        j = static_cast<std::uint32_t>(
            state_ves[i].universe().align_unchecked(s[i], options.alignment));
      }
      std::memcpy(key.data() + i * sizeof j, &j, sizeof j);
    }
    return key;
  }

  // The state part of every rule distance into `base`, from a key of state_key().
  void state_part_from_key(const std::string& key) const {
    base.assign(n(), 0.0);
    for (std::size_t i = 0; i < m(); ++i) {
      std::uint32_t j = kDontCare;
      std::memcpy(&j, key.data() + i * sizeof j, sizeof j);
      if (j == kDontCare) continue;
      detail::accumulate_squares(isa, base.data(), state_cache[i].data(), state_ves[i].values()[j],
                                 n());
    }
  }

  std::string state_part(std::span<const double> s) const {
    std::string key = state_key(s);
    state_part_from_key(key);
    return key;
  }

  static double finish(const detail::ShepardSums& s) {
    if (s.hits > 0) return s.hit_sum / s.hits;
    if (s.den != 0 && !std::isnan(s.den)) return s.num / s.den;
    return kNaN;
  }

  void invalidate() const {
    cache.clear();
    cache_bytes = 0;
  }

  Entry& build_entry(const std::string& key) const {
    const std::size_t na = actions.size();
    const std::size_t bytes = na * n() * sizeof(double);
    if (cache_bytes + bytes > options.weight_cache_bytes) invalidate();
    Entry e;
    e.w.resize(na * n());
    e.den.resize(na);
    e.hit.resize(na);
    x2.resize(n());
    for (std::size_t v = 0; v < na; ++v) {
      double* w = e.w.data() + v * n();
      detail::add_action_square(isa, base.data(), action_cache.data(), action_ve_values[v],
                                x2.data(), n());
      std::size_t hits = 0;
      for (std::size_t r = 0; r < n(); ++r)
        hits += x2[r] == 0 ? 1 : 0;
      if (hits > 0) {
        for (std::size_t r = 0; r < n(); ++r)
          w[r] = x2[r] == 0 ? 1.0 : 0.0;
        e.den[v] = double(hits);
        e.hit[v] = 1;
      } else {
        // The same lane-wise sums as the cold kernel, so cached and cold results agree bit for bit.
        const auto s = detail::shepard(isa, x2.data(), q.data(), n(), power);
        detail::inverse_power(isa, x2.data(), w, n(), power);
        e.den[v] = s.den;
        e.hit[v] = 0;
      }
    }
    cache_bytes += bytes;
    return cache.emplace(key, std::move(e)).first->second;
  }

  void action_values(std::span<const double> s, std::span<double> out) const {
    if (out.size() != actions.size()) {
      throw Error(ErrorCategory::kValidation, "action_values: output buffer has the wrong size");
    }
    const std::string key = state_key(s);
    const bool use_cache =
        options.weight_cache_bytes >= actions.size() * n() * sizeof(double) && n() > 0;
    if (use_cache) {
      auto it = cache.find(key);
      if (it == cache.end()) state_part_from_key(key);
      Entry& e = it != cache.end() ? it->second : build_entry(key);
      if (e.q_version != q_version) {
        e.q_values.resize(actions.size());
        for (std::size_t v = 0; v < actions.size(); ++v) {
          const double num = detail::dot(isa, e.w.data() + v * n(), q.data(), n());
          const double den = e.den[v];
          e.q_values[v] = (e.hit[v] || (den != 0 && !std::isnan(den))) ? num / den : kNaN;
        }
        e.q_version = q_version;
      }
      std::copy(e.q_values.begin(), e.q_values.end(), out.begin());
      return;
    }
    state_part_from_key(key);
    for (std::size_t v = 0; v < actions.size(); ++v) {
      out[v] = finish(detail::shepard_action(isa, base.data(), action_cache.data(),
                                             action_ve_values[v], q.data(), n(), power));
    }
  }
};

QModel::QModel(std::vector<VagueEnvironment> state_ves, VagueEnvironment action_ve,
               std::vector<double> actions, QModelOptions options)
    : impl_(std::make_unique<Impl>(std::move(state_ves), std::move(action_ve), std::move(actions),
                                   options)) {}
QModel::QModel(const QModel& o) : impl_(std::make_unique<Impl>(*o.impl_)) {}
QModel& QModel::operator=(const QModel& o) {
  if (this != &o) impl_ = std::make_unique<Impl>(*o.impl_);
  return *this;
}
QModel::QModel(QModel&&) noexcept = default;
QModel& QModel::operator=(QModel&&) noexcept = default;
QModel::~QModel() = default;

std::size_t QModel::state_dims() const noexcept {
  return impl_->m();
}
std::size_t QModel::size() const noexcept {
  return impl_->n();
}
double QModel::lambda() const noexcept {
  return impl_->power.lambda;
}
const std::vector<double>& QModel::actions() const noexcept {
  return impl_->actions;
}
const VagueEnvironment& QModel::state_ve(std::size_t i) const noexcept {
  return impl_->state_ves[i];
}
const VagueEnvironment& QModel::action_ve() const noexcept {
  return impl_->action_ve;
}

std::size_t QModel::add_rule(std::span<const double> state, double action, double q) {
  auto& d = *impl_;
  d.check_state(state);
  if (!std::isnan(action) && !d.action_ve.universe().contains(action)) {
    throw Error(ErrorCategory::kNumeric, fmt::format("action {} is outside its universe", action));
  }
  if (!std::isfinite(q)) throw Error(ErrorCategory::kNumeric, "q must be finite");
  for (std::size_t i = 0; i < d.m(); ++i) {
    const auto& ve = d.state_ves[i];
    d.state_cache[i].push_back(
        std::isnan(state[i]) ? kNaN
                             : ve.values()[ve.universe().align(state[i], Alignment::kArgmin)]);
  }
  d.action_cache.push_back(std::isnan(action) ? kNaN : d.action_value(action));
  d.raw_states.insert(d.raw_states.end(), state.begin(), state.end());
  d.raw_actions.push_back(action);
  d.q.push_back(q);
  ++d.q_version;
  d.invalidate();
  return d.n() - 1;
}

void QModel::remove_rule(std::size_t k) {
  auto& d = *impl_;
  if (k >= d.n()) throw Error(ErrorCategory::kValidation, fmt::format("no rule {}", k));
  const auto kk = static_cast<std::ptrdiff_t>(k);
  for (auto& c : d.state_cache)
    c.erase(c.begin() + kk);
  d.action_cache.erase(d.action_cache.begin() + kk);
  d.raw_states.erase(d.raw_states.begin() + kk * static_cast<std::ptrdiff_t>(d.m()),
                     d.raw_states.begin() + (kk + 1) * static_cast<std::ptrdiff_t>(d.m()));
  d.raw_actions.erase(d.raw_actions.begin() + kk);
  d.q.erase(d.q.begin() + kk);
  ++d.q_version;
  d.invalidate();
}

double QModel::q(std::size_t k) const noexcept {
  return impl_->q[k];
}
void QModel::set_q(std::size_t k, double q) {
  if (k >= size()) throw Error(ErrorCategory::kValidation, fmt::format("no rule {}", k));
  if (!std::isfinite(q)) throw Error(ErrorCategory::kNumeric, "q must be finite");
  impl_->q[k] = q;
  ++impl_->q_version;
}
std::span<const double> QModel::qs() const noexcept {
  return impl_->q;
}
std::span<const double> QModel::state_of(std::size_t k) const noexcept {
  return {impl_->raw_states.data() + k * impl_->m(), impl_->m()};
}
double QModel::action_of(std::size_t k) const noexcept {
  return impl_->raw_actions[k];
}

std::optional<std::size_t> QModel::find_rule(std::span<const double> state, double action) const {
  const auto& d = *impl_;
  if (state.size() != d.m()) throw Error(ErrorCategory::kValidation, "find_rule: wrong state size");
  for (std::size_t k = 0; k < d.n(); ++k) {
    if (!same(d.raw_actions[k], action)) continue;
    const double* s = d.raw_states.data() + k * d.m();
    bool eq = true;
    for (std::size_t i = 0; i < d.m() && eq; ++i)
      eq = same(s[i], state[i]);
    if (eq) return k;
  }
  return std::nullopt;
}

double QModel::evaluate(std::span<const double> state, double action) const {
  const auto& d = *impl_;
  if (!std::isnan(action) && !d.action_ve.universe().contains(action)) {
    throw Error(ErrorCategory::kNumeric, fmt::format("action {} is outside its universe", action));
  }
  (void)d.state_part(state);
  return Impl::finish(detail::shepard_action(d.isa, d.base.data(), d.action_cache.data(),
                                             d.action_value(action), d.q.data(), d.n(), d.power));
}

std::vector<double> QModel::weights(std::span<const double> state, double action) const {
  std::vector<double> w(size());
  weights(state, action, w);
  return w;
}

void QModel::weights(std::span<const double> state, double action, std::span<double> out) const {
  const auto& d = *impl_;
  if (out.size() != d.n()) throw Error(ErrorCategory::kValidation, "weights: wrong buffer size");
  if (!std::isnan(action) && !d.action_ve.universe().contains(action)) {
    throw Error(ErrorCategory::kNumeric, fmt::format("action {} is outside its universe", action));
  }
  (void)d.state_part(state);
  d.x2.resize(d.n());
  detail::add_action_square(d.isa, d.base.data(), d.action_cache.data(), d.action_value(action),
                            d.x2.data(), d.n());
  if (std::any_of(d.x2.begin(), d.x2.end(), [](double v) { return v == 0; })) {
    for (std::size_t k = 0; k < d.n(); ++k)
      out[k] = d.x2[k] == 0 ? 1.0 : 0.0;
    return;
  }
  detail::inverse_power(d.isa, d.x2.data(), out.data(), d.n(), d.power);
  double sum = 0;
  for (const double w : out)
    sum += w;
  if (sum == 0 || std::isnan(sum)) {
    std::fill(out.begin(), out.end(), kNaN);
    return;
  }
  for (auto& w : out)
    w /= sum;
}

void QModel::action_values(std::span<const double> state, std::span<double> out) const {
  impl_->action_values(state, out);
}

std::size_t QModel::best_action(std::span<const double> state) const {
  std::vector<double> qv(impl_->actions.size());
  impl_->action_values(state, qv);
  std::size_t best = 0;
  double best_q = -std::numeric_limits<double>::infinity();
  bool found = false;
  for (std::size_t v = 0; v < qv.size(); ++v) {
    if (!std::isnan(qv[v]) && (!found || qv[v] > best_q)) {
      best = v;
      best_q = qv[v];
      found = true;
    }
  }
  return best;
}

void QModel::clear_weight_cache() const {
  impl_->invalidate();
}

RuleBase QModel::to_rule_base() const {
  const auto& d = *impl_;
  auto ves = d.state_ves;
  ves.push_back(d.action_ve);
  RuleBase rb(std::move(ves));
  rb.set_lambda(d.power.lambda);
  std::vector<double> a(d.m() + 1);
  for (std::size_t k = 0; k < d.n(); ++k) {
    std::copy_n(d.raw_states.begin() + static_cast<std::ptrdiff_t>(k * d.m()), d.m(), a.begin());
    a[d.m()] = d.raw_actions[k];
    rb.add_rule(a, d.q[k]);
  }
  return rb;
}

}  // namespace ethoarena::five
