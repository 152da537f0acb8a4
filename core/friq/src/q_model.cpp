#include "ethoarena/friq/q_model.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <string>
#include <unordered_map>

#include "ethoarena/common/error.hpp"
#include "ethoarena/five/kernels.hpp"
#include "fmt/format.h"

namespace ethoarena::friq {

namespace kernels = five::kernels;
using five::Alignment;
using five::VagueEnvironment;

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr std::uint32_t kDontCare = std::numeric_limits<std::uint32_t>::max();

// Writes v as key slot i: one NaN, and -0.0 as 0.0, so keys compare as find_rule compares values.
void put_key_value(std::string& key, std::size_t i, double v) {
  v = std::isnan(v) ? kNaN : v + 0.0;
  std::memcpy(key.data() + i * sizeof v, &v, sizeof v);
}

}  // namespace

struct QModel::Impl {
  std::vector<VagueEnvironment> state_ves;
  VagueEnvironment action_ve;
  std::vector<double> actions;
  QModelOptions options;
  kernels::Power power;
  kernels::Isa isa;
  std::vector<double> action_ve_values;  // VE value of every entry of `actions`
  std::size_t stride = 0;                // actions padded to a multiple of 4 (SIMD lanes)
  std::vector<double> action_lanes;      // action_ve_values padded with NaN to `stride`

  std::vector<double> raw_states;                // row-major rule states (m per rule)
  std::vector<double> raw_actions;               // rule actions
  std::vector<std::vector<double>> state_cache;  // [dim][rule] VE values, NaN = don't care
  std::vector<double> action_cache;              // [rule] VE value, NaN = don't care
  std::vector<double> q;

  // Rules that share their state antecedents (a state group) share the state part b of their
  // distance, and x = b + (a_j - a_v)^2 takes only as many values per group as there are distinct
  // squared action differences (the cart-pole actions: 40, against 21 x 21 pairs). The grouped
  // cold path takes one inverse power per (group, distinct difference) instead of one per (rule,
  // action) and sums them in rule order: the same doubles, the same sums, bit-identical results.
  std::vector<double> action_terms;               // distinct (a_j - a_v)^2, padded to 8 with 1.0
  std::vector<std::int64_t> term_index;           // [slot j][lane v] index into action_terms
  std::vector<std::uint32_t> group_of;            // [rule]
  std::vector<std::int32_t> action_slot;          // [rule] index into actions, -1 = not listed
  std::size_t unlisted = 0;                       // rules with action_slot -1
  std::vector<std::vector<double>> group_states;  // [dim][group] VE values
  std::unordered_map<std::string, std::uint32_t> group_index;
  mutable std::vector<double> group_x;
  mutable std::vector<double> best_values;  // best_action's action values
  mutable std::vector<double> group_w;

  // Exact-antecedent index for find_rule (first rule with that key).
  std::unordered_map<std::string, std::size_t> rule_index;

  // Per quantised state (aligned indices): the Shepard weight of every (rule, action) pair,
  // rule-major (w = 0 for exact hits), the per-action weight sums in rule order and the exact
  // hits. Appending a rule extends the rows in place (sums stay in rule order, so results are
  // bit-identical to a cold evaluation); removing one drops every entry (`epoch`).
  struct Entry {
    std::vector<double> o;  // VE value of each state coordinate (NaN = don't care)
    std::size_t rows = 0;
    std::uint64_t epoch = 0;
    std::vector<double> w;                         // rows x stride
    std::vector<double> den;                       // stride
    std::vector<std::vector<std::uint32_t>> hits;  // per action
    std::vector<double> q_values;                  // last action values computed from this entry
    std::uint64_t q_version = ~std::uint64_t{0};   // q_version they belong to
  };
  std::uint64_t q_version = 0;  // bumped by every q or rule change
  std::uint64_t epoch = 0;      // bumped by removals
  mutable std::unordered_map<std::string, Entry> cache;
  mutable std::size_t cache_bytes = 0;
  mutable std::vector<double> base;
  mutable std::vector<double> x2;
  mutable std::vector<double> chunk_w;
  mutable std::vector<unsigned char> chunk_hit;
  mutable std::vector<double> num;
  mutable std::vector<double> den;
  mutable std::vector<double> hit_sum;
  mutable std::vector<double> hit_count;
  mutable std::vector<double> values;
  mutable Entry scratch;

  // The learner asks about s and s' alternately: the two most recent raw states and their entries
  // skip the alignment and the hash look-up. Pointers into `cache`, so a copy starts empty.
  struct Recent {
    std::array<std::vector<double>, 2> state;
    std::array<Entry*, 2> entry{};
    std::size_t next = 0;
    Recent() = default;
    Recent(const Recent&) {}
    Recent& operator=(const Recent&) {
      clear();
      return *this;
    }
    void clear() { entry = {}; }
  };
  mutable Recent recent;

  // The cached entry of raw state s when it is one of the two most recent and up to date.
  Entry* recent_entry(std::span<const double> s) const {
    for (std::size_t i = 0; i < 2; ++i) {
      Entry* e = recent.entry[i];
      if (e != nullptr && e->rows == n() && e->epoch == epoch &&
          recent.state[i].size() == s.size() &&
          std::memcmp(recent.state[i].data(), s.data(), s.size() * sizeof(double)) == 0) {
        return e;
      }
    }
    return nullptr;
  }

  Entry& cached_entry(std::span<const double> s) const {
    if (Entry* e = recent_entry(s)) return *e;
    Entry& e = entry(state_key(s));
    recent.state[recent.next].assign(s.begin(), s.end());
    recent.entry[recent.next] = &e;
    recent.next = 1 - recent.next;
    return e;
  }

  Impl(std::vector<VagueEnvironment> s, VagueEnvironment a, std::vector<double> acts,
       QModelOptions o)
      : state_ves(std::move(s)),
        action_ve(std::move(a)),
        actions(std::move(acts)),
        options(o),
        power(kernels::Power::of(o.lambda ? *o.lambda : double(state_ves.size() + 1))),
        isa(kernels::isa_for(o.kernel)) {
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
    stride = (actions.size() + 3) / 4 * 4;
    action_lanes = action_ve_values;
    action_lanes.resize(stride, kNaN);
    state_cache.resize(state_ves.size());
    group_states.resize(state_ves.size());
    build_action_terms();
  }

  void build_action_terms() {
    std::unordered_map<std::uint64_t, std::int32_t> seen;
    term_index.assign(na() * stride, 0);
    for (std::size_t j = 0; j < na(); ++j) {
      for (std::size_t v = 0; v < na(); ++v) {
        const double t = action_ve_values[j] - action_ve_values[v];
        const double sq = t * t;
        std::uint64_t bits = 0;
        std::memcpy(&bits, &sq, sizeof sq);
        const auto [it, added] = seen.try_emplace(bits, std::int32_t(action_terms.size()));
        if (added) action_terms.push_back(sq);
        term_index[j * stride + v] = it->second;
      }
    }
    // Padded lanes read term 0; their sums are never used.
    action_terms.resize((action_terms.size() + 7) / 8 * 8, 1.0);
  }

  static std::string values_key(const std::vector<std::vector<double>>& cols, std::size_t k) {
    std::string key(cols.size() * sizeof(double), '\0');
    for (std::size_t i = 0; i < cols.size(); ++i)
      put_key_value(key, i, cols[i][k]);
    return key;
  }

  // Files rule k (already in the caches) under its state group and its action slot.
  void classify(std::size_t k) {
    const auto [it, added] =
        group_index.try_emplace(values_key(state_cache, k), std::uint32_t(group_index.size()));
    if (added) {
      for (std::size_t i = 0; i < m(); ++i)
        group_states[i].push_back(state_cache[i][k]);
    }
    group_of.push_back(it->second);
    std::int32_t slot = -1;
    for (std::size_t v = 0; v < na() && slot < 0; ++v) {
      if (action_cache[k] == action_ve_values[v]) slot = std::int32_t(v);
    }
    action_slot.push_back(slot);
    if (slot < 0) ++unlisted;
  }

  void reclassify() {
    group_of.clear();
    action_slot.clear();
    unlisted = 0;
    group_index.clear();
    for (auto& g : group_states)
      g.clear();
    for (std::size_t k = 0; k < n(); ++k)
      classify(k);
  }

  // The grouped cold path pays off when it needs clearly fewer inverse powers.
  [[nodiscard]] bool grouped_usable() const noexcept {
    return options.group_weights && unlisted == 0 && n() > 0 &&
           2 * group_index.size() * action_terms.size() <= n() * stride;
  }

  // Cold action values through the group weights; false (nothing written) when some rule is an
  // exact hit, which the per-rule path handles.
  bool grouped_values(std::span<const double> o, std::span<double> out) const {
    const std::size_t groups = group_index.size();
    const std::size_t terms = action_terms.size();
    state_part_of(group_states, o, 0, groups);
    if (std::any_of(base.begin(), base.end(), [](double b) { return b == 0; })) return false;
    group_x.resize(groups * terms);
    for (std::size_t g = 0; g < groups; ++g) {
      double* x = group_x.data() + g * terms;
      for (std::size_t i = 0; i < terms; ++i)
        x[i] = base[g] + action_terms[i];
    }
    group_w.resize(group_x.size());
    kernels::inverse_power(isa, group_x.data(), group_w.data(), group_x.size(), power);
    num.assign(stride, 0.0);
    den.assign(stride, 0.0);
    kernels::gathered_rows(isa, group_w.data(), terms, group_of.data(), action_slot.data(),
                           term_index.data(), q.data(), n(), stride, num.data(), den.data());
    for (std::size_t v = 0; v < na(); ++v)
      out[v] = den[v] != 0 && !std::isnan(den[v]) ? num[v] / den[v] : kNaN;
    return true;
  }

  [[nodiscard]] std::size_t m() const noexcept { return state_ves.size(); }
  [[nodiscard]] std::size_t n() const noexcept { return q.size(); }
  [[nodiscard]] std::size_t na() const noexcept { return actions.size(); }
  [[nodiscard]] bool cache_enabled() const noexcept {
    return options.weight_cache_bytes >= stride * sizeof(double);
  }

  [[nodiscard]] double action_value(double a) const {
    if (std::isnan(a)) return kNaN;
    return action_ve.values()[action_ve.universe().align(a, options.alignment)];
  }

  void check_action(double a) const {
    if (!std::isnan(a) && !action_ve.universe().contains(a)) {
      throw Error(ErrorCategory::kNumeric, fmt::format("action {} is outside its universe", a));
    }
  }

  // Index into `actions` of an action value listed there (weights of listed actions are cached).
  [[nodiscard]] std::optional<std::size_t> listed(double a) const noexcept {
    for (std::size_t v = 0; v < na(); ++v) {
      if (actions[v] == a) return v;
    }
    return std::nullopt;
  }

  static std::string rule_key(std::span<const double> state, double action) {
    std::string key((state.size() + 1) * sizeof(double), '\0');
    for (std::size_t i = 0; i < state.size(); ++i)
      put_key_value(key, i, state[i]);
    put_key_value(key, state.size(), action);
    return key;
  }

  void rebuild_index() {
    rule_index.clear();
    for (std::size_t k = 0; k < n(); ++k) {
      rule_index.emplace(rule_key({raw_states.data() + k * m(), m()}, raw_actions[k]), k);
    }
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

  std::vector<double> observed_values(const std::string& key) const {
    std::vector<double> o(m(), kNaN);
    for (std::size_t i = 0; i < m(); ++i) {
      std::uint32_t j = kDontCare;
      std::memcpy(&j, key.data() + i * sizeof j, sizeof j);
      if (j != kDontCare) o[i] = state_ves[i].values()[j];
    }
    return o;
  }

  // The state part of the distances of rules [from, n()) into base[0 .. n() - from).
  void state_part(std::span<const double> o, std::size_t from) const {
    state_part_of(state_cache, o, from, n() - from);
  }

  // base[r] = sum over the observed dims of (cols[dim][from + r] - o[dim])^2, r < count; the one
  // loop behind the per-rule and the per-group distances, so both get the same doubles.
  void state_part_of(const std::vector<std::vector<double>>& cols, std::span<const double> o,
                     std::size_t from, std::size_t count) const {
    base.assign(count, 0.0);
    for (std::size_t i = 0; i < m(); ++i) {
      if (std::isnan(o[i])) continue;
      kernels::accumulate_squares(isa, base.data(), cols[i].data() + from, o[i], count);
    }
  }

  static double finish(const kernels::ShepardSums& s) {
    if (s.hits > 0) return s.hit_sum / s.hits;
    if (s.den != 0 && !std::isnan(s.den)) return s.num / s.den;
    return kNaN;
  }

  void invalidate() const {
    recent.clear();
    cache.clear();
    cache_bytes = 0;
  }

  // Brings `e` up to the current rule count.
  void extend(Entry& e) const {
    if (e.epoch != epoch || e.rows > n()) {
      e.rows = 0;
      e.epoch = epoch;
      e.w.clear();
      e.den.assign(stride, 0.0);
      e.hits.assign(na(), {});
      e.q_version = ~std::uint64_t{0};
    }
    if (e.rows == n()) return;
    const std::size_t from = e.rows;
    const std::size_t added = n() - from;
    state_part(e.o, from);
    e.w.resize(n() * stride);
    chunk_hit.resize(added);
    kernels::action_rows(isa, base.data(), action_cache.data() + from, action_lanes.data(), stride,
                         added, power, e.w.data() + from * stride, e.den.data(), chunk_hit.data());
    for (std::size_t r = 0; r < added; ++r) {
      if (chunk_hit[r] == 0) continue;
      for (std::size_t v = 0; v < na(); ++v) {
        const double t = action_cache[from + r] - action_lanes[v];
        if (base[r] + (t == t ? t * t : 0.0) == 0) {
          e.hits[v].push_back(static_cast<std::uint32_t>(from + r));
        }
      }
    }
    e.rows = n();
    e.q_version = ~std::uint64_t{0};
  }

  Entry& entry(const std::string& key) const {
    auto it = cache.find(key);
    if (it == cache.end()) {
      Entry e;
      e.o = observed_values(key);
      e.epoch = epoch;
      e.den.assign(stride, 0.0);
      e.hits.assign(na(), {});
      it = cache.emplace(key, std::move(e)).first;
    }
    const std::size_t before = it->second.w.size();
    extend(it->second);
    cache_bytes += (it->second.w.size() - std::min(before, it->second.w.size())) * sizeof(double);
    if (cache_bytes > options.weight_cache_bytes && cache.size() > 1) {
      // Over budget: keep only this entry.
      Entry keep = std::move(it->second);
      cache.clear();
      recent.clear();
      cache_bytes = keep.w.size() * sizeof(double);
      it = cache.emplace(key, std::move(keep)).first;
    }
    return it->second;
  }

  // The entry for state s: cached, or a fresh scratch one without the cache.
  const Entry& entry_for(std::span<const double> s) const {
    if (cache_enabled()) return cached_entry(s);
    const std::string key = state_key(s);
    scratch.o = observed_values(key);
    scratch.epoch = epoch + 1;  // forces a rebuild
    extend(scratch);
    return scratch;
  }

  [[nodiscard]] double value_of(const Entry& e, std::size_t v) const {
    if (e.q_version == q_version) return e.q_values[v];  // the same sums, already done
    if (!e.hits[v].empty()) {
      double sum = 0;
      for (const auto k : e.hits[v])
        sum += q[k];
      return sum / double(e.hits[v].size());
    }
    double s = 0;
    for (std::size_t k = 0; k < e.rows; ++k)
      s += e.w[k * stride + v] * q[k];
    const double d = e.den[v];
    return d != 0 && !std::isnan(d) ? s / d : kNaN;
  }

  void values_of(const Entry& e, std::span<double> out) const {
    num.assign(stride, 0.0);
    kernels::accumulate_rows(isa, e.w.data(), q.data(), e.rows, stride, num.data());
    for (std::size_t v = 0; v < na(); ++v) {
      if (!e.hits[v].empty()) {
        double sum = 0;
        for (const auto k : e.hits[v])
          sum += q[k];
        out[v] = sum / double(e.hits[v].size());
      } else {
        const double d = e.den[v];
        out[v] = d != 0 && !std::isnan(d) ? num[v] / d : kNaN;
      }
    }
  }

  // Cold action values: the same rule-order sums as an entry, in cache-sized chunks of rules.
  void cold_values(const std::string& key, std::span<double> out) const {
    const auto o = observed_values(key);
    if (grouped_usable() && grouped_values(o, out)) return;
    state_part(o, 0);
    constexpr std::size_t kChunk = 128;
    chunk_w.resize(kChunk * stride);
    chunk_hit.resize(kChunk);
    num.assign(stride, 0.0);
    den.assign(stride, 0.0);
    hit_sum.assign(na(), 0.0);
    hit_count.assign(na(), 0.0);
    for (std::size_t from = 0; from < n(); from += kChunk) {
      const std::size_t rows = std::min(kChunk, n() - from);
      kernels::action_rows(isa, base.data() + from, action_cache.data() + from, action_lanes.data(),
                           stride, rows, power, chunk_w.data(), den.data(), chunk_hit.data());
      kernels::accumulate_rows(isa, chunk_w.data(), q.data() + from, rows, stride, num.data());
      for (std::size_t r = 0; r < rows; ++r) {
        if (chunk_hit[r] == 0) continue;
        for (std::size_t v = 0; v < na(); ++v) {
          const double t = action_cache[from + r] - action_lanes[v];
          if (base[from + r] + (t == t ? t * t : 0.0) == 0) {
            hit_sum[v] += q[from + r];
            hit_count[v] += 1.0;
          }
        }
      }
    }
    for (std::size_t v = 0; v < na(); ++v) {
      if (hit_count[v] > 0) {
        out[v] = hit_sum[v] / hit_count[v];
      } else {
        out[v] = den[v] != 0 && !std::isnan(den[v]) ? num[v] / den[v] : kNaN;
      }
    }
  }

  void action_values(std::span<const double> s, std::span<double> out) const {
    if (out.size() != na()) {
      throw Error(ErrorCategory::kValidation, "action_values: output buffer has the wrong size");
    }
    if (cache_enabled() && n() > 0) {
      Entry& e = cached_entry(s);
      if (e.q_version != q_version) {
        e.q_values.resize(na());
        values_of(e, e.q_values);
        e.q_version = q_version;
      }
      std::copy(e.q_values.begin(), e.q_values.end(), out.begin());
      return;
    }
    cold_values(state_key(s), out);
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
  d.classify(d.n() - 1);
  d.rule_index.emplace(Impl::rule_key(state, action), d.n() - 1);
  ++d.q_version;  // cached weight rows are extended in place on the next use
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
  ++d.epoch;
  d.invalidate();
  d.rebuild_index();
  d.reclassify();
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
  const auto it = d.rule_index.find(Impl::rule_key(state, action));
  if (it == d.rule_index.end()) return std::nullopt;
  return it->second;
}

double QModel::evaluate(std::span<const double> state, double action) const {
  const auto& d = *impl_;
  d.check_action(action);
  const auto v = d.listed(action);
  if (v && d.cache_enabled() && d.n() > 0) return d.value_of(d.entry_for(state), *v);
  const auto o = d.observed_values(d.state_key(state));
  d.state_part(o, 0);
  return Impl::finish(kernels::shepard_ordered(d.base.data(), d.action_cache.data(),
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
  d.check_action(action);
  if (const auto v = d.listed(action); v && d.cache_enabled()) {
    const auto& e = d.entry_for(state);
    if (!e.hits[*v].empty()) {
      std::fill(out.begin(), out.end(), 0.0);
      for (const auto k : e.hits[*v])
        out[k] = 1.0;
      return;
    }
    const double sum = e.den[*v];
    if (sum == 0 || std::isnan(sum)) {
      std::fill(out.begin(), out.end(), kNaN);
      return;
    }
    for (std::size_t k = 0; k < d.n(); ++k)
      out[k] = e.w[k * d.stride + *v] / sum;
    return;
  }
  d.state_part(d.observed_values(d.state_key(state)), 0);
  d.x2.resize(d.n());
  kernels::add_action_square(d.isa, d.base.data(), d.action_cache.data(), d.action_value(action),
                             d.x2.data(), d.n());
  kernels::normalised_weights(d.isa, d.x2.data(), out.data(), d.n(), d.power);
}

void QModel::significant_weights(std::span<const double> state, double action, double threshold,
                                 std::vector<std::pair<std::size_t, double>>& out) const {
  const auto& d = *impl_;
  d.check_action(action);
  out.clear();
  const auto v = d.listed(action);
  if (!v || !d.cache_enabled()) {
    std::vector<double> all(d.n());
    weights(state, action, all);
    for (std::size_t k = 0; k < all.size(); ++k) {
      if (all[k] > threshold) out.emplace_back(k, all[k]);
    }
    return;
  }
  const auto& e = d.entry_for(state);
  if (!e.hits[*v].empty()) {
    if (1.0 > threshold) {
      for (const auto k : e.hits[*v])
        out.emplace_back(k, 1.0);
    }
    return;
  }
  const double sum = e.den[*v];
  if (sum == 0 || std::isnan(sum)) return;  // no valid conclusion: all weights NaN
  // w / sum > threshold is tested exactly only for the rules passing a conservative
  // multiply-based pre-filter: a division per rule would dominate the learner's update.
  const double bound = threshold * sum * (1.0 - 1e-9);
  for (std::size_t k = 0; k < e.rows; ++k) {
    const double w = e.w[k * d.stride + *v];
    if (w >= bound) {
      const double normalised = w / sum;
      if (normalised > threshold) out.emplace_back(k, normalised);
    }
  }
}

void QModel::action_values(std::span<const double> state, std::span<double> out) const {
  impl_->action_values(state, out);
}

std::size_t QModel::best_action(std::span<const double> state) const {
  std::vector<double>& qv = impl_->best_values;
  qv.resize(impl_->actions.size());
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

five::RuleBase QModel::to_rule_base() const {
  const auto& d = *impl_;
  auto ves = d.state_ves;
  ves.push_back(d.action_ve);
  five::RuleBase rb(std::move(ves));
  rb.set_lambda(d.power.lambda);
  std::vector<double> a(d.m() + 1);
  for (std::size_t k = 0; k < d.n(); ++k) {
    std::copy_n(d.raw_states.begin() + static_cast<std::ptrdiff_t>(k * d.m()), d.m(), a.begin());
    a[d.m()] = d.raw_actions[k];
    rb.add_rule(a, d.q[k]);
  }
  return rb;
}

}  // namespace ethoarena::friq
