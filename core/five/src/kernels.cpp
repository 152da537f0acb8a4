#include "kernels.hpp"

#include <cmath>

namespace ethoarena::five::detail {

namespace {

constexpr std::size_t kLanes = 8;

template <int L>
[[gnu::always_inline]] inline double inv_pow(double x, double lambda) {
  if constexpr (L == 0) {
    return std::pow(x, -0.5 * lambda);
  } else if constexpr (L % 2 == 0) {
    double p = x;
    for (int i = 1; i < L / 2; ++i) p *= x;
    return 1.0 / p;
  } else {
    double p = std::sqrt(x);
    for (int i = 0; i < L / 2; ++i) p *= x;
    return 1.0 / p;
  }
}

[[gnu::always_inline]] inline void accumulate_body(double* acc, const double* c, double o,
                                                   std::size_t n) {
  for (std::size_t r = 0; r < n; ++r) {
    const double d = c[r] - o;
    acc[r] += d == d ? d * d : 0.0;
  }
}

[[gnu::always_inline]] inline void add_action_body(const double* base, const double* a, double av,
                                                   double* x, std::size_t n) {
  for (std::size_t r = 0; r < n; ++r) {
    const double t = a[r] - av;
    x[r] = base[r] + (t == t ? t * t : 0.0);
  }
}

// Lane-wise accumulators so the compiler vectorises the reductions without reassociating.
template <int L, bool Action>
[[gnu::always_inline]] inline ShepardSums shepard_body(const double* base, const double* a,
                                                       double av, const double* b, std::size_t n,
                                                       double lambda) {
  double num[kLanes] = {};
  double den[kLanes] = {};
  double hs[kLanes] = {};
  double hc[kLanes] = {};
  const std::size_t blocks = n / kLanes * kLanes;
  auto one = [&](std::size_t r, std::size_t j) {
    double x = base[r];
    if constexpr (Action) {
      const double t = a[r] - av;
      x = x + (t == t ? t * t : 0.0);
    }
    const bool hit = x == 0;
    const double w = inv_pow<L>(hit ? 1.0 : x, lambda);
    num[j] += hit ? 0.0 : w * b[r];
    den[j] += hit ? 0.0 : w;
    hs[j] += hit ? b[r] : 0.0;
    hc[j] += hit ? 1.0 : 0.0;
  };
  for (std::size_t r = 0; r < blocks; r += kLanes) {
    for (std::size_t j = 0; j < kLanes; ++j) one(r + j, j);
  }
  for (std::size_t r = blocks; r < n; ++r) one(r, 0);
  ShepardSums s;
  for (std::size_t j = 0; j < kLanes; ++j) {
    s.num += num[j];
    s.den += den[j];
    s.hit_sum += hs[j];
    s.hits += hc[j];
  }
  return s;
}

template <bool Action>
[[gnu::always_inline]] inline ShepardSums shepard_dispatch(const double* base, const double* a,
                                                           double av, const double* b,
                                                           std::size_t n, Power p) {
  switch (p.integer) {
    case 1: return shepard_body<1, Action>(base, a, av, b, n, p.lambda);
    case 2: return shepard_body<2, Action>(base, a, av, b, n, p.lambda);
    case 3: return shepard_body<3, Action>(base, a, av, b, n, p.lambda);
    case 4: return shepard_body<4, Action>(base, a, av, b, n, p.lambda);
    case 5: return shepard_body<5, Action>(base, a, av, b, n, p.lambda);
    case 6: return shepard_body<6, Action>(base, a, av, b, n, p.lambda);
    case 7: return shepard_body<7, Action>(base, a, av, b, n, p.lambda);
    case 8: return shepard_body<8, Action>(base, a, av, b, n, p.lambda);
    default: return shepard_body<0, Action>(base, a, av, b, n, p.lambda);
  }
}

template <int L>
[[gnu::always_inline]] inline void inverse_power_body(const double* x, double* w, std::size_t n,
                                                      double lambda) {
  for (std::size_t r = 0; r < n; ++r) w[r] = inv_pow<L>(x[r], lambda);
}

[[gnu::always_inline]] inline void inverse_power_dispatch(const double* x, double* w,
                                                          std::size_t n, Power p) {
  switch (p.integer) {
    case 1: return inverse_power_body<1>(x, w, n, p.lambda);
    case 2: return inverse_power_body<2>(x, w, n, p.lambda);
    case 3: return inverse_power_body<3>(x, w, n, p.lambda);
    case 4: return inverse_power_body<4>(x, w, n, p.lambda);
    case 5: return inverse_power_body<5>(x, w, n, p.lambda);
    case 6: return inverse_power_body<6>(x, w, n, p.lambda);
    case 7: return inverse_power_body<7>(x, w, n, p.lambda);
    case 8: return inverse_power_body<8>(x, w, n, p.lambda);
    default: return inverse_power_body<0>(x, w, n, p.lambda);
  }
}

[[gnu::always_inline]] inline double dot_body(const double* w, const double* q, std::size_t n) {
  double acc[kLanes] = {};
  const std::size_t blocks = n / kLanes * kLanes;
  for (std::size_t r = 0; r < blocks; r += kLanes) {
    for (std::size_t j = 0; j < kLanes; ++j) acc[j] += w[r + j] * q[r + j];
  }
  for (std::size_t r = blocks; r < n; ++r) acc[0] += w[r] * q[r];
  double s = 0;
  for (double v : acc) s += v;
  return s;
}

// One set of entry points per ISA. The bodies are identical; only the code generation differs.
#define ETHOARENA_FIVE_KERNELS(SUFFIX, TARGET)                                                  \
  TARGET void accumulate_##SUFFIX(double* acc, const double* c, double o, std::size_t n) {     \
    accumulate_body(acc, c, o, n);                                                              \
  }                                                                                             \
  TARGET void add_action_##SUFFIX(const double* base, const double* a, double av, double* x,   \
                                  std::size_t n) {                                              \
    add_action_body(base, a, av, x, n);                                                         \
  }                                                                                             \
  TARGET ShepardSums shepard_##SUFFIX(const double* x, const double* b, std::size_t n,         \
                                      Power p) {                                                \
    return shepard_dispatch<false>(x, nullptr, 0.0, b, n, p);                                   \
  }                                                                                             \
  TARGET ShepardSums shepard_action_##SUFFIX(const double* base, const double* a, double av,   \
                                             const double* b, std::size_t n, Power p) {         \
    return shepard_dispatch<true>(base, a, av, b, n, p);                                        \
  }                                                                                             \
  TARGET void inverse_power_##SUFFIX(const double* x, double* w, std::size_t n, Power p) {     \
    inverse_power_dispatch(x, w, n, p);                                                         \
  }                                                                                             \
  TARGET double dot_##SUFFIX(const double* w, const double* q, std::size_t n) {                \
    return dot_body(w, q, n);                                                                   \
  }

// A macro is the only way to stamp out the same functions with different target attributes.
ETHOARENA_FIVE_KERNELS(baseline, )
ETHOARENA_FIVE_KERNELS(avx2, [[gnu::target("avx2,fma")]])
ETHOARENA_FIVE_KERNELS(avx512, [[gnu::target("avx512f,avx512dq,avx512vl,avx2,fma")]])
#undef ETHOARENA_FIVE_KERNELS

}  // namespace

Isa detected_isa() noexcept {
  static const Isa isa = [] {
    __builtin_cpu_init();
    if (__builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512dq") &&
        __builtin_cpu_supports("avx512vl")) {
      return Isa::kAvx512;
    }
    if (__builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma")) return Isa::kAvx2;
    return Isa::kBaseline;
  }();
  return isa;
}

Isa usable_isa(Isa wanted) noexcept {
  const Isa best = detected_isa();
  return static_cast<int>(wanted) <= static_cast<int>(best) ? wanted : best;
}

const char* isa_name(Isa isa) noexcept {
  switch (isa) {
    case Isa::kAvx512: return "avx512";
    case Isa::kAvx2: return "avx2";
    case Isa::kBaseline: return "baseline";
  }
  return "baseline";
}

Power Power::of(double lambda) noexcept {
  Power p;
  p.lambda = lambda;
  if (lambda == std::floor(lambda) && lambda >= 1 && lambda <= 8) p.integer = int(lambda);
  return p;
}

void accumulate_squares(Isa isa, double* acc, const double* c, double o, std::size_t n) noexcept {
  switch (isa) {
    case Isa::kAvx512: return accumulate_avx512(acc, c, o, n);
    case Isa::kAvx2: return accumulate_avx2(acc, c, o, n);
    case Isa::kBaseline: return accumulate_baseline(acc, c, o, n);
  }
}

void add_action_square(Isa isa, const double* base, const double* a, double av, double* x,
                       std::size_t n) noexcept {
  switch (isa) {
    case Isa::kAvx512: return add_action_avx512(base, a, av, x, n);
    case Isa::kAvx2: return add_action_avx2(base, a, av, x, n);
    case Isa::kBaseline: return add_action_baseline(base, a, av, x, n);
  }
}

ShepardSums shepard(Isa isa, const double* x, const double* b, std::size_t n, Power p) noexcept {
  switch (isa) {
    case Isa::kAvx512: return shepard_avx512(x, b, n, p);
    case Isa::kAvx2: return shepard_avx2(x, b, n, p);
    case Isa::kBaseline: break;
  }
  return shepard_baseline(x, b, n, p);
}

ShepardSums shepard_action(Isa isa, const double* base, const double* a, double av,
                           const double* b, std::size_t n, Power p) noexcept {
  switch (isa) {
    case Isa::kAvx512: return shepard_action_avx512(base, a, av, b, n, p);
    case Isa::kAvx2: return shepard_action_avx2(base, a, av, b, n, p);
    case Isa::kBaseline: break;
  }
  return shepard_action_baseline(base, a, av, b, n, p);
}

void inverse_power(Isa isa, const double* x, double* w, std::size_t n, Power p) noexcept {
  switch (isa) {
    case Isa::kAvx512: return inverse_power_avx512(x, w, n, p);
    case Isa::kAvx2: return inverse_power_avx2(x, w, n, p);
    case Isa::kBaseline: return inverse_power_baseline(x, w, n, p);
  }
}

double dot(Isa isa, const double* w, const double* q, std::size_t n) noexcept {
  switch (isa) {
    case Isa::kAvx512: return dot_avx512(w, q, n);
    case Isa::kAvx2: return dot_avx2(w, q, n);
    case Isa::kBaseline: break;
  }
  return dot_baseline(w, q, n);
}

}  // namespace ethoarena::five::detail
