#include "ethoarena/friq/q_function.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <limits>
#include <unordered_map>

#include "ethoarena/common/error.hpp"
#include "ethoarena/friq/problem.hpp"
#include "ethoarena/friq/universe.hpp"

#ifdef ETHOARENA_FRIQ_HAS_FIVE
#include "ethoarena/five/q_model.hpp"
#endif

namespace ethoarena::friq {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// 1 / rd^lambda; integer lambdas (FRIQ's case) by repeated multiplication.
struct InversePower {
  double lambda;
  int integer;  // 0 = use std::pow
  explicit InversePower(double l)
      : lambda(l), integer(l == std::floor(l) && l >= 1 && l <= 16 ? static_cast<int>(l) : 0) {}
  [[nodiscard]] double operator()(double rd) const {
    if (integer == 0) return 1.0 / std::pow(rd, lambda);
    double p = rd;
    for (int i = 1; i < integer; ++i)
      p *= rd;
    return 1.0 / p;
  }
};

struct StateKeyHash {
  std::size_t operator()(const std::vector<double>& key) const noexcept {
    std::uint64_t h = 1469598103934665603ULL;
    for (const double v : key) {
      std::uint64_t bits = 0;
      std::memcpy(&bits, &v, sizeof bits);
      h = (h ^ bits) * 1099511628211ULL;
      h ^= h >> 29;
    }
    return static_cast<std::size_t>(h);
  }
};

struct StateKeyEqual {
  bool operator()(const std::vector<double>& a, const std::vector<double>& b) const noexcept {
    return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
  }
};

/// Per observed state: the Shepard weights of every (rule, action) pair, rule-major.
/// acc[v] += w[k * stride + v] * q[k] over the rules in order, with the `Blocks * 4` running sums
/// held in registers (one sum per action, so the result is bit-identical to a scalar loop).
template <std::size_t Blocks>
[[gnu::always_inline]] inline void accumulate_blocks(const double* w, const double* q,
                                                     std::size_t rows, double* acc) {
  constexpr std::size_t kWidth = Blocks * 4;
  double local[kWidth] = {};
  for (std::size_t k = 0; k < rows; ++k) {
    const double qk = q[k];
    const double* wk = w + k * kWidth;
    for (std::size_t v = 0; v < kWidth; ++v)
      local[v] += wk[v] * qk;
  }
  for (std::size_t v = 0; v < kWidth; ++v)
    acc[v] = local[v];
}

/// Vectorised across actions (AVX2 when the CPU has it; no FMA, so rounding is unchanged).
__attribute__((target_clones("avx2", "default"))) void accumulate_actions(
    const double* w, const double* q, std::size_t rows, std::size_t stride, double* acc) {
  switch (stride) {
    case 4:
      return accumulate_blocks<1>(w, q, rows, acc);
    case 8:
      return accumulate_blocks<2>(w, q, rows, acc);
    case 12:
      return accumulate_blocks<3>(w, q, rows, acc);
    case 16:
      return accumulate_blocks<4>(w, q, rows, acc);
    case 20:
      return accumulate_blocks<5>(w, q, rows, acc);
    case 24:
      return accumulate_blocks<6>(w, q, rows, acc);
    default:
      break;
  }
  for (std::size_t v = 0; v < stride; ++v)
    acc[v] = 0.0;
  for (std::size_t k = 0; k < rows; ++k) {
    const double qk = q[k];
    const double* wk = w + k * stride;
    for (std::size_t v = 0; v < stride; ++v)
      acc[v] += wk[v] * qk;
  }
}

struct StateEntry {
  std::vector<double> state_ve;  // VE value of each state coordinate (NaN = don't care)
  std::size_t rows = 0;          // rules covered
  std::uint64_t epoch = 0;
  std::vector<double> w;     // rows x stride (actions padded to a multiple of 4 with zeros)
  std::vector<double> wsum;  // per action, summed in rule order
  std::vector<std::vector<std::uint32_t>> hits;  // exact hits per action
};

class FriqModel final : public QApproximator {
 public:
  FriqModel(const Problem& problem, const RuleBase& rules, bool cache)
      : rules_(problem.antecedent_count()),
        cache_enabled_(cache),
        power_(double(problem.antecedent_count())) {
    for (std::size_t d = 0; d < problem.antecedent_count(); ++d) {
      const Dimension& dim = problem.dimension(d);
      universes_.emplace_back(dim.universe, dim.steepness);
    }
    states_ = problem.state_count();
    for (const double a : problem.action.values)
      action_ve_.push_back(universes_.back().vague(a));
    action_values_ = problem.action.values;
    stride_ = (action_ve_.size() + 3) / 4 * 4;
    if (rules.antecedent_count() != problem.antecedent_count()) {
      throw Error(ErrorCategory::kValidation,
                  fmt::format("rule base has {} antecedents, {} needs {}", rules.antecedent_count(),
                              problem.name, problem.antecedent_count()));
    }
    for (std::size_t k = 0; k < rules.size(); ++k)
      append(rules.antecedents(k), rules.q(k));
  }

  std::size_t size() const override { return rules_.size(); }
  double q(std::size_t k) const override { return qs_[k]; }
  void set_q(std::size_t k, double q) override {
    qs_[k] = q;
    rules_.set_q(k, q);
  }
  std::size_t find(std::span<const double> antecedents) const override {
    lookup_.assign(antecedents.begin(), antecedents.end());
    for (double& v : lookup_)
      v += 0.0;  // -0.0 == 0.0, as the reference's comparison
    const auto it = index_.find(lookup_);
    return it == index_.end() ? rules_.size() : it->second;
  }

  void append(std::span<const double> antecedents, double q) override {
    std::vector<double> key(antecedents.begin(), antecedents.end());
    for (double& v : key)
      v += 0.0;
    index_.emplace(std::move(key), rules_.size());
    rules_.append(antecedents, q);
    qs_.push_back(q);
    for (std::size_t d = 0; d < antecedents.size(); ++d) {
      rule_ve_.push_back(std::isnan(antecedents[d]) ? kNaN : universes_[d].vague(antecedents[d]));
    }
  }

  double evaluate(std::span<const double> state, std::size_t action) override {
    check_state(state);
    check_action(action);
    if (!cache_enabled_) {
      // Same arithmetic as a cache row, for one action only.
      const std::size_t n = size();
      const std::size_t dims = states_ + 1;
      fill_state_ve(state, scratch_state_ve_);
      double wq = 0, wsum = 0, hit_sum = 0;
      std::size_t hit_count = 0;
      for (std::size_t k = 0; k < n; ++k) {
        const double d2 = state_sum(&rule_ve_[k * dims], scratch_state_ve_) +
                          action_term(rule_ve_[k * dims + states_], action_ve_[action]);
        if (d2 == 0) {
          hit_sum += qs_[k];
          ++hit_count;
        } else {
          const double w = power_(std::sqrt(d2));
          wq += w * qs_[k];
          wsum += w;
        }
      }
      if (hit_count > 0) return hit_sum / static_cast<double>(hit_count);
      return wsum > 0 ? wq / wsum : kNaN;
    }
    const StateEntry& e = entry(state);
    return value_of(e, action);
  }

  double evaluate_point(std::span<const double> point) override {
    if (point.size() != states_ + 1)
      throw Error(ErrorCategory::kValidation, "wrong point dimension");
    if (cache_enabled_) {
      // New-rule positions are grid points: reuse the cached weights when the action is listed.
      for (std::size_t v = 0; v < action_values_.size(); ++v) {
        if (action_values_[v] == point[states_]) return value_of(entry(point.first(states_)), v);
      }
    }
    const std::size_t n = size();
    const std::size_t dims = states_ + 1;
    fill_state_ve(point.first(states_), scratch_state_ve_);
    const double a_ve =
        std::isnan(point[states_]) ? kNaN : universes_[states_].vague(point[states_]);
    double wq = 0, wsum = 0, hit_sum = 0;
    std::size_t hit_count = 0;
    for (std::size_t k = 0; k < n; ++k) {
      const double d2 = state_sum(&rule_ve_[k * dims], scratch_state_ve_) +
                        action_term(rule_ve_[k * dims + states_], a_ve);
      if (d2 == 0) {
        hit_sum += qs_[k];
        ++hit_count;
      } else {
        const double w = power_(std::sqrt(d2));
        wq += w * qs_[k];
        wsum += w;
      }
    }
    if (hit_count > 0) return hit_sum / static_cast<double>(hit_count);
    return wsum > 0 ? wq / wsum : kNaN;
  }

  std::size_t best_action(std::span<const double> state, double& value) override {
    check_state(state);
    const StateEntry& e = cache_enabled_ ? entry(state) : fresh_entry(state);
    const std::size_t actions = action_ve_.size();
    values_.assign(stride_, 0.0);
    double* acc = values_.data();
    accumulate_actions(e.w.data(), qs_.data(), e.rows, stride_, acc);
    std::size_t best = 0;
    double best_value = kNaN;
    for (std::size_t v = 0; v < actions; ++v) {
      double qv = 0;
      if (!e.hits[v].empty()) {
        double s = 0;
        for (const auto k : e.hits[v])
          s += qs_[k];
        qv = s / static_cast<double>(e.hits[v].size());
      } else {
        qv = e.wsum[v] > 0 ? acc[v] / e.wsum[v] : kNaN;
      }
      if (!std::isnan(qv) && (std::isnan(best_value) || qv > best_value)) {
        best_value = qv;
        best = v;
      }
    }
    value = best_value;
    return best;
  }

  void weights(std::span<const double> state, std::size_t action,
               std::vector<double>& out) override {
    check_state(state);
    check_action(action);
    const StateEntry& e = cache_enabled_ ? entry(state) : fresh_entry(state);
    out.assign(e.rows, 0.0);
    if (!e.hits[action].empty()) {
      for (const auto k : e.hits[action])
        out[k] = 1.0;
      return;
    }
    const double sum = e.wsum[action];
    for (std::size_t k = 0; k < e.rows; ++k)
      out[k] = e.w[k * stride_ + action] / sum;
  }

  void significant_weights(std::span<const double> state, std::size_t action, double threshold,
                           std::vector<std::pair<std::size_t, double>>& out) override {
    check_state(state);
    check_action(action);
    const StateEntry& e = cache_enabled_ ? entry(state) : fresh_entry(state);
    out.clear();
    if (!e.hits[action].empty()) {
      if (1.0 > threshold) {
        for (const auto k : e.hits[action])
          out.emplace_back(k, 1.0);
      }
      return;
    }
    // w / sum > threshold, tested exactly only for the few rules that pass a conservative
    // multiply-based pre-filter (divisions for every rule dominated the update otherwise).
    const double sum = e.wsum[action];
    const double bound = threshold * sum * (1.0 - 1e-9);
    for (std::size_t k = 0; k < e.rows; ++k) {
      const double w = e.w[k * stride_ + action];
      if (w >= bound) {
        const double normalised = w / sum;
        if (normalised > threshold) out.emplace_back(k, normalised);
      }
    }
  }

  RuleBase rules() const override { return rules_; }

 private:
  void check_action(std::size_t action) const {
    if (action >= action_ve_.size()) {
      throw Error(
          ErrorCategory::kValidation,
          fmt::format("action index {} out of range ({} actions)", action, action_ve_.size()));
    }
  }

  void check_state(std::span<const double> state) const {
    if (state.size() != states_) {
      throw Error(ErrorCategory::kValidation,
                  fmt::format("state has {} values, the model {}", state.size(), states_));
    }
  }

  void fill_state_ve(std::span<const double> state, std::vector<double>& out) const {
    out.resize(states_);
    for (std::size_t d = 0; d < states_; ++d) {
      out[d] = std::isnan(state[d]) ? kNaN : universes_[d].vague(state[d]);
    }
  }

  double state_sum(const double* rule_ve, const std::vector<double>& state_ve) const {
    double s = 0;
    for (std::size_t d = 0; d < states_; ++d) {
      const double diff = rule_ve[d] - state_ve[d];
      if (!std::isnan(diff)) s += diff * diff;
    }
    return s;
  }

  static double action_term(double rule_ve, double action_ve) {
    const double diff = rule_ve - action_ve;
    return std::isnan(diff) ? 0.0 : diff * diff;
  }

  double value_of(const StateEntry& e, std::size_t action) const {
    const auto& hits = e.hits[action];
    if (!hits.empty()) {
      double s = 0;
      for (const auto k : hits)
        s += qs_[k];
      return s / static_cast<double>(hits.size());
    }
    double wq = 0;
    for (std::size_t k = 0; k < e.rows; ++k)
      wq += e.w[k * stride_ + action] * qs_[k];
    return e.wsum[action] > 0 ? wq / e.wsum[action] : kNaN;
  }

  /// Brings `e` up to the current rule count (rows are only ever appended between epochs).
  void extend(StateEntry& e) {
    const std::size_t n = size();
    const std::size_t actions = action_ve_.size();
    const std::size_t dims = states_ + 1;
    if (e.epoch != epoch_ || e.rows > n) {
      e.rows = 0;
      e.epoch = epoch_;
      e.w.clear();
      e.wsum.assign(actions, 0.0);
      e.hits.assign(actions, {});
    }
    e.w.resize(n * stride_, 0.0);
    for (std::size_t k = e.rows; k < n; ++k) {
      const double* rv = &rule_ve_[k * dims];
      const double ssum = state_sum(rv, e.state_ve);
      double* wk = &e.w[k * stride_];
      for (std::size_t v = 0; v < actions; ++v) {
        const double d2 = ssum + action_term(rv[states_], action_ve_[v]);
        if (d2 == 0) {
          e.hits[v].push_back(static_cast<std::uint32_t>(k));
          wk[v] = 0.0;
        } else {
          wk[v] = power_(std::sqrt(d2));
          e.wsum[v] += wk[v];
        }
      }
    }
    e.rows = n;
  }

  StateEntry& entry(std::span<const double> state) {
    // Keyed by the aligned (vague) coordinates: raw values that align to the same universe points
    // (e.g. a quantised 3 deg and the grid's 0.0524) share one entry.
    fill_state_ve(state, key_);
    // The learner asks about s and s' alternately: two most-recent entries skip the hash look-up.
    for (auto& [key, cached] : recent_) {
      if (cached != nullptr && key.size() == key_.size() &&
          std::memcmp(key.data(), key_.data(), key_.size() * sizeof(double)) == 0) {
        extend(*cached);
        return *cached;
      }
    }
    auto it = cache_.find(key_);
    if (it == cache_.end()) {
      if (cache_.size() >= kMaxEntries) {
        cache_.clear();
        recent_ = {};
      }
      StateEntry e;
      e.state_ve = key_;
      e.epoch = epoch_;
      e.wsum.assign(action_ve_.size(), 0.0);
      e.hits.assign(action_ve_.size(), {});
      e.w.reserve(std::max<std::size_t>(64, 2 * size()) * stride_);
      it = cache_.emplace(key_, std::move(e)).first;
    }
    extend(it->second);
    recent_[next_recent_].first = key_;
    recent_[next_recent_].second = &it->second;
    next_recent_ = 1 - next_recent_;
    return it->second;
  }

  StateEntry& fresh_entry(std::span<const double> state) {
    scratch_entry_.rows = 0;
    scratch_entry_.epoch = epoch_ + 1;  // forces a full rebuild
    fill_state_ve(state, scratch_entry_.state_ve);
    extend(scratch_entry_);
    return scratch_entry_;
  }

  static constexpr std::size_t kMaxEntries = 4096;

  RuleBase rules_;
  std::vector<double> qs_;
  std::vector<double> rule_ve_;  // size() x (states + 1)
  std::vector<Universe> universes_;
  std::vector<double> action_ve_;
  std::vector<double> action_values_;
  std::size_t stride_ = 0;
  std::size_t states_ = 0;
  bool cache_enabled_;
  InversePower power_;
  std::uint64_t epoch_ = 0;
  std::unordered_map<std::vector<double>, StateEntry, StateKeyHash, StateKeyEqual> cache_;
  std::vector<double> key_;
  std::unordered_map<std::vector<double>, std::size_t, StateKeyHash, StateKeyEqual> index_;
  mutable std::vector<double> lookup_;
  std::array<std::pair<std::vector<double>, StateEntry*>, 2> recent_{};
  std::size_t next_recent_ = 0;
  std::vector<double> values_;
  std::vector<double> scratch_state_ve_;
  StateEntry scratch_entry_;
};

}  // namespace

bool five_backend_available() noexcept {
#ifdef ETHOARENA_FRIQ_HAS_FIVE
  return true;
#else
  return false;
#endif
}

void QApproximator::significant_weights(std::span<const double> state, std::size_t action,
                                        double threshold,
                                        std::vector<std::pair<std::size_t, double>>& out) {
  std::vector<double> all;
  weights(state, action, all);
  out.clear();
  for (std::size_t k = 0; k < all.size(); ++k) {
    if (all[k] > threshold) out.emplace_back(k, all[k]);
  }
}

std::unique_ptr<QApproximator> make_five_model(const Problem& problem, const RuleBase& rules,
                                               bool cache);

std::unique_ptr<QApproximator> make_q_model(const Problem& problem, const RuleBase& rules,
                                            QOptions options) {
  if (rules.antecedent_count() != problem.antecedent_count()) {
    throw Error(ErrorCategory::kValidation,
                fmt::format("rule base has {} antecedents, {} needs {}", rules.antecedent_count(),
                            problem.name, problem.antecedent_count()));
  }
  if (options.backend == QBackend::kFive) return make_five_model(problem, rules, options.cache);
  return std::make_unique<FriqModel>(problem, rules, options.cache);
}

}  // namespace ethoarena::friq
