#include "ethoarena/five/kernels.hpp"

#include <algorithm>
#include <limits>

// GCC 12 reports a false "may be used uninitialized" inside its own _mm512_sqrt_pd.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
#include <immintrin.h>

#include <cmath>
#include <cstdint>
#include <type_traits>

namespace ethoarena::five::kernels {

namespace {

constexpr std::size_t kLanes = 8;

// x^(-lambda/2) with the same operation sequence as the SIMD kernels: for integer lambda,
// p = sqrt(x) (odd lambda) or x, times x until p = x^(lambda/2), then 1/p.
[[gnu::always_inline]] inline double inv_pow(double x, const Power& pw) {
  if (pw.integer == 0) return std::pow(x, -0.5 * pw.lambda);
  const int l = pw.integer;
  double p = l % 2 == 1 ? std::sqrt(x) : x;
  for (int i = l % 2 == 0 ? 1 : 0; i < l / 2; ++i)
    p *= x;
  return 1.0 / p;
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
template <bool Action>
[[gnu::always_inline]] inline ShepardSums shepard_body(const double* base, const double* a,
                                                       double av, const double* b, std::size_t n,
                                                       const Power& pw) {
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
    const double w = inv_pow(hit ? 1.0 : x, pw);
    num[j] += hit ? 0.0 : w * b[r];
    den[j] += hit ? 0.0 : w;
    hs[j] += hit ? b[r] : 0.0;
    hc[j] += hit ? 1.0 : 0.0;
  };
  for (std::size_t r = 0; r < blocks; r += kLanes) {
    for (std::size_t j = 0; j < kLanes; ++j)
      one(r + j, j);
  }
  for (std::size_t r = blocks; r < n; ++r)
    one(r, r - blocks);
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
  return shepard_body<Action>(base, a, av, b, n, p);
}

[[gnu::always_inline]] inline void inverse_power_dispatch(const double* x, double* w, std::size_t n,
                                                          Power p) {
  for (std::size_t r = 0; r < n; ++r)
    w[r] = inv_pow(x[r], p);
}

[[gnu::always_inline]] inline double dot_body(const double* w, const double* q, std::size_t n) {
  double acc[kLanes] = {};
  const std::size_t blocks = n / kLanes * kLanes;
  for (std::size_t r = 0; r < blocks; r += kLanes) {
    for (std::size_t j = 0; j < kLanes; ++j)
      acc[j] += w[r + j] * q[r + j];
  }
  for (std::size_t r = blocks; r < n; ++r)
    acc[r - blocks] += w[r] * q[r];
  double s = 0;
  for (double v : acc)
    s += v;
  return s;
}

// One set of entry points per ISA. The bodies are identical; only the code generation differs.
#define ETHOARENA_FIVE_KERNELS(SUFFIX, TARGET)                                                   \
  TARGET void accumulate_##SUFFIX(double* acc, const double* c, double o, std::size_t n) {       \
    accumulate_body(acc, c, o, n);                                                               \
  }                                                                                              \
  TARGET void add_action_##SUFFIX(const double* base, const double* a, double av, double* x,     \
                                  std::size_t n) {                                               \
    add_action_body(base, a, av, x, n);                                                          \
  }                                                                                              \
  [[maybe_unused]] TARGET ShepardSums shepard_##SUFFIX(const double* x, const double* b,         \
                                                       std::size_t n, Power p) {                 \
    return shepard_dispatch<false>(x, nullptr, 0.0, b, n, p);                                    \
  }                                                                                              \
  [[maybe_unused]] TARGET ShepardSums shepard_action_##SUFFIX(                                   \
      const double* base, const double* a, double av, const double* b, std::size_t n, Power p) { \
    return shepard_dispatch<true>(base, a, av, b, n, p);                                         \
  }                                                                                              \
  TARGET void inverse_power_##SUFFIX(const double* x, double* w, std::size_t n, Power p) {       \
    inverse_power_dispatch(x, w, n, p);                                                          \
  }                                                                                              \
  TARGET double dot_##SUFFIX(const double* w, const double* q, std::size_t n) {                  \
    return dot_body(w, q, n);                                                                    \
  }

// A macro is the only way to stamp out the same functions with different target attributes.
ETHOARENA_FIVE_KERNELS(baseline, )
ETHOARENA_FIVE_KERNELS(avx2, [[gnu::target("avx2,fma")]])
ETHOARENA_FIVE_KERNELS(avx512, [[gnu::target("avx512f,avx512dq,avx512vl,avx2,fma")]])
#undef ETHOARENA_FIVE_KERNELS

// Explicit SIMD Shepard kernels. Lane j of the 8 accumulators always takes the rules r with
// r % 8 == j, in order, exactly like the scalar kernel above, and the operations are the same
// (no FMA: contraction is off and the intrinsics are separate mul/add), so all versions agree bit
// for bit.
template <bool Action>
[[gnu::target("avx512f,avx512dq,avx512vl,avx2,fma")]] ShepardSums shepard_simd512(
    const double* base, const double* a, double av, const double* b, std::size_t n, int l) {
  const __m512d zero = _mm512_setzero_pd();
  const __m512d one = _mm512_set1_pd(1.0);
  const __m512d vav = _mm512_set1_pd(av);
  __m512d num = zero, den = zero, hs = zero, hc = zero;
  for (std::size_t r = 0; r < n; r += 8) {
    const std::size_t left = n - r;
    const __mmask8 active = left >= 8 ? __mmask8(0xFF) : __mmask8((1u << left) - 1);
    __m512d x = _mm512_maskz_loadu_pd(active, base + r);
    if constexpr (Action) {
      const __m512d t = _mm512_sub_pd(_mm512_maskz_loadu_pd(active, a + r), vav);
      const __mmask8 ordered = _mm512_cmp_pd_mask(t, t, _CMP_ORD_Q);
      x = _mm512_add_pd(x, _mm512_maskz_mul_pd(ordered, t, t));
    }
    const __m512d q = _mm512_maskz_loadu_pd(active, b + r);
    const __mmask8 hit = _mm512_cmp_pd_mask(x, zero, _CMP_EQ_OQ) & active;
    const __mmask8 miss = __mmask8(~hit) & active;
    const __m512d xs = _mm512_mask_blend_pd(hit, x, one);
    __m512d w;
    __m512d p = l % 2 == 1 ? _mm512_sqrt_pd(xs) : xs;
    for (int i = l % 2 == 0 ? 1 : 0; i < l / 2; ++i)
      p = _mm512_mul_pd(p, xs);
    w = _mm512_div_pd(one, p);
    num = _mm512_mask_add_pd(num, miss, num, _mm512_mul_pd(w, q));
    den = _mm512_mask_add_pd(den, miss, den, w);
    hs = _mm512_mask_add_pd(hs, hit, hs, q);
    hc = _mm512_mask_add_pd(hc, hit, hc, one);
  }
  alignas(64) double lanes[4][8];
  _mm512_store_pd(lanes[0], num);
  _mm512_store_pd(lanes[1], den);
  _mm512_store_pd(lanes[2], hs);
  _mm512_store_pd(lanes[3], hc);
  ShepardSums s;
  for (std::size_t j = 0; j < 8; ++j) {
    s.num += lanes[0][j];
    s.den += lanes[1][j];
    s.hit_sum += lanes[2][j];
    s.hits += lanes[3][j];
  }
  return s;
}

template <bool Action>
[[gnu::target("avx2,fma")]] ShepardSums shepard_simd256(const double* base, const double* a,
                                                        double av, const double* b, std::size_t n,
                                                        int l) {
  const __m256d zero = _mm256_setzero_pd();
  const __m256d one = _mm256_set1_pd(1.0);
  const __m256d vav = _mm256_set1_pd(av);
  __m256d num[2] = {zero, zero}, den[2] = {zero, zero}, hs[2] = {zero, zero}, hc[2] = {zero, zero};
  const __m256i lane = _mm256_set_epi64x(3, 2, 1, 0);
  for (std::size_t r = 0; r < n; r += 4) {
    const std::size_t half = (r / 4) % 2;
    const long long left = static_cast<long long>(n - r);
    const __m256d active = _mm256_castsi256_pd(_mm256_cmpgt_epi64(_mm256_set1_epi64x(left), lane));
    __m256d x = _mm256_maskload_pd(base + r, _mm256_castpd_si256(active));
    if constexpr (Action) {
      const __m256d t = _mm256_sub_pd(_mm256_maskload_pd(a + r, _mm256_castpd_si256(active)), vav);
      const __m256d ordered = _mm256_cmp_pd(t, t, _CMP_ORD_Q);
      x = _mm256_add_pd(x, _mm256_and_pd(ordered, _mm256_mul_pd(t, t)));
    }
    const __m256d q = _mm256_maskload_pd(b + r, _mm256_castpd_si256(active));
    const __m256d hit = _mm256_and_pd(_mm256_cmp_pd(x, zero, _CMP_EQ_OQ), active);
    const __m256d miss = _mm256_andnot_pd(hit, active);
    const __m256d xs = _mm256_blendv_pd(x, one, hit);
    __m256d p = l % 2 == 1 ? _mm256_sqrt_pd(xs) : xs;
    for (int i = l % 2 == 0 ? 1 : 0; i < l / 2; ++i)
      p = _mm256_mul_pd(p, xs);
    const __m256d w = _mm256_div_pd(one, p);
    num[half] = _mm256_blendv_pd(num[half], _mm256_add_pd(num[half], _mm256_mul_pd(w, q)), miss);
    den[half] = _mm256_blendv_pd(den[half], _mm256_add_pd(den[half], w), miss);
    hs[half] = _mm256_blendv_pd(hs[half], _mm256_add_pd(hs[half], q), hit);
    hc[half] = _mm256_blendv_pd(hc[half], _mm256_add_pd(hc[half], one), hit);
  }
  alignas(32) double lanes[4][8];
  for (int h = 0; h < 2; ++h) {
    _mm256_store_pd(lanes[0] + 4 * h, num[h]);
    _mm256_store_pd(lanes[1] + 4 * h, den[h]);
    _mm256_store_pd(lanes[2] + 4 * h, hs[h]);
    _mm256_store_pd(lanes[3] + 4 * h, hc[h]);
  }
  ShepardSums s;
  for (std::size_t j = 0; j < 8; ++j) {
    s.num += lanes[0][j];
    s.den += lanes[1][j];
    s.hit_sum += lanes[2][j];
    s.hits += lanes[3][j];
  }
  return s;
}

template <bool Action>
ShepardSums shepard512(const double* base, const double* a, double av, const double* b,
                       std::size_t n, Power p) {
  if (p.integer == 0) return shepard_dispatch<Action>(base, a, av, b, n, p);  // std::pow: scalar
  return shepard_simd512<Action>(base, a, av, b, n, p.integer);
}

template <bool Action>
ShepardSums shepard256(const double* base, const double* a, double av, const double* b,
                       std::size_t n, Power p) {
  if (p.integer == 0) return shepard_dispatch<Action>(base, a, av, b, n, p);
  return shepard_simd256<Action>(base, a, av, b, n, p.integer);
}

// Rule-major kernels (QModel with a shared action grid). Same operation sequence in every
// version: x = base + (t == t ? t * t : 0), w = x == 0 ? 0 : inv_pow(x), den += w, acc += w * q.
[[gnu::always_inline]] inline void action_rows_body(const double* base, const double* a,
                                                    const double* av, std::size_t stride,
                                                    std::size_t n, const Power& pw, double* w,
                                                    double* den, unsigned char* row_hit) {
  for (std::size_t r = 0; r < n; ++r) {
    const double b = base[r];
    const double ar = a[r];
    double* wr = w + r * stride;
    unsigned char hit = 0;
    for (std::size_t v = 0; v < stride; ++v) {
      const double t = ar - av[v];
      const double x = b + (t == t ? t * t : 0.0);
      const bool h = x == 0;
      hit |= h ? 1 : 0;
      wr[v] = h ? 0.0 : inv_pow(x, pw);
      den[v] += wr[v];
    }
    row_hit[r] = hit;
  }
}

[[gnu::always_inline]] inline void accumulate_rows_body(const double* w, const double* q,
                                                        std::size_t n, std::size_t stride,
                                                        double* acc) {
  for (std::size_t r = 0; r < n; ++r) {
    const double qr = q[r];
    const double* wr = w + r * stride;
    for (std::size_t v = 0; v < stride; ++v)
      acc[v] += wr[v] * qr;
  }
}

[[gnu::target("avx2,fma")]] void action_rows_simd256(const double* base, const double* a,
                                                     const double* av, std::size_t stride,
                                                     std::size_t n, int l, double* w, double* den,
                                                     unsigned char* row_hit) {
  const __m256d zero = _mm256_setzero_pd();
  const __m256d one = _mm256_set1_pd(1.0);
  for (std::size_t r = 0; r < n; ++r) {
    const __m256d b = _mm256_set1_pd(base[r]);
    const __m256d ar = _mm256_set1_pd(a[r]);
    double* wr = w + r * stride;
    int hit_bits = 0;
    for (std::size_t v = 0; v < stride; v += 4) {
      const __m256d t = _mm256_sub_pd(ar, _mm256_loadu_pd(av + v));
      const __m256d ordered = _mm256_cmp_pd(t, t, _CMP_ORD_Q);
      const __m256d x = _mm256_add_pd(b, _mm256_and_pd(ordered, _mm256_mul_pd(t, t)));
      const __m256d hit = _mm256_cmp_pd(x, zero, _CMP_EQ_OQ);
      hit_bits |= _mm256_movemask_pd(hit);
      const __m256d xs = _mm256_blendv_pd(x, one, hit);
      __m256d p = l % 2 == 1 ? _mm256_sqrt_pd(xs) : xs;
      for (int i = l % 2 == 0 ? 1 : 0; i < l / 2; ++i)
        p = _mm256_mul_pd(p, xs);
      const __m256d wv = _mm256_andnot_pd(hit, _mm256_div_pd(one, p));
      _mm256_storeu_pd(wr + v, wv);
      _mm256_storeu_pd(den + v, _mm256_add_pd(_mm256_loadu_pd(den + v), wv));
    }
    row_hit[r] = hit_bits != 0 ? 1 : 0;
  }
}

[[gnu::target("avx512f,avx512dq,avx512vl,avx2,fma")]] void action_rows_simd512(
    const double* base, const double* a, const double* av, std::size_t stride, std::size_t n, int l,
    double* w, double* den, unsigned char* row_hit) {
  const __m512d zero = _mm512_setzero_pd();
  const __m512d one = _mm512_set1_pd(1.0);
  for (std::size_t r = 0; r < n; ++r) {
    const __m512d b = _mm512_set1_pd(base[r]);
    const __m512d ar = _mm512_set1_pd(a[r]);
    double* wr = w + r * stride;
    unsigned hit_bits = 0;
    for (std::size_t v = 0; v < stride; v += 8) {
      const __m512d t = _mm512_sub_pd(ar, _mm512_loadu_pd(av + v));
      const __mmask8 ordered = _mm512_cmp_pd_mask(t, t, _CMP_ORD_Q);
      const __m512d x = _mm512_add_pd(b, _mm512_maskz_mul_pd(ordered, t, t));
      const __mmask8 hit = _mm512_cmp_pd_mask(x, zero, _CMP_EQ_OQ);
      hit_bits |= hit;
      const __m512d xs = _mm512_mask_blend_pd(hit, x, one);
      __m512d p = l % 2 == 1 ? _mm512_sqrt_pd(xs) : xs;
      for (int i = l % 2 == 0 ? 1 : 0; i < l / 2; ++i)
        p = _mm512_mul_pd(p, xs);
      const __m512d wv = _mm512_maskz_div_pd(__mmask8(~hit), one, p);
      _mm512_storeu_pd(wr + v, wv);
      _mm512_storeu_pd(den + v, _mm512_add_pd(_mm512_loadu_pd(den + v), wv));
    }
    row_hit[r] = hit_bits != 0 ? 1 : 0;
  }
}

// Running sums held in registers for the common widths (FRIQ: 21 actions -> 24 lanes).
template <std::size_t Blocks>
[[gnu::target("avx2,fma")]] void accumulate_rows_fixed256(const double* w, const double* q,
                                                          std::size_t n, double* acc) {
  __m256d s[Blocks];
  for (std::size_t b = 0; b < Blocks; ++b)
    s[b] = _mm256_loadu_pd(acc + 4 * b);
  for (std::size_t r = 0; r < n; ++r) {
    const __m256d qr = _mm256_set1_pd(q[r]);
    const double* wr = w + r * Blocks * 4;
    for (std::size_t b = 0; b < Blocks; ++b)
      s[b] = _mm256_add_pd(s[b], _mm256_mul_pd(_mm256_loadu_pd(wr + 4 * b), qr));
  }
  for (std::size_t b = 0; b < Blocks; ++b)
    _mm256_storeu_pd(acc + 4 * b, s[b]);
}

[[gnu::target("avx2,fma")]] void accumulate_rows_simd256(const double* w, const double* q,
                                                         std::size_t n, std::size_t stride,
                                                         double* acc) {
  switch (stride) {
    case 4:
      return accumulate_rows_fixed256<1>(w, q, n, acc);
    case 8:
      return accumulate_rows_fixed256<2>(w, q, n, acc);
    case 12:
      return accumulate_rows_fixed256<3>(w, q, n, acc);
    case 16:
      return accumulate_rows_fixed256<4>(w, q, n, acc);
    case 20:
      return accumulate_rows_fixed256<5>(w, q, n, acc);
    case 24:
      return accumulate_rows_fixed256<6>(w, q, n, acc);
    default:
      return accumulate_rows_body(w, q, n, stride, acc);
  }
}

// Rows shared by many rules (QModel's grouped cold path): rule r's weight in lane v is
// w[group[r] * terms + index[slot[r] * stride + v]], one of the few distinct weights of its state
// group. The sums are the rule-order sums of action_rows + accumulate_rows: bit-identical results.
[[gnu::always_inline]] inline void gathered_rows_body(const double* w, std::size_t terms,
                                                      const std::uint32_t* group,
                                                      const std::int32_t* slot,
                                                      const std::int64_t* index, const double* q,
                                                      std::size_t n, std::size_t stride,
                                                      double* num, double* den) {
  for (std::size_t r = 0; r < n; ++r) {
    const double qr = q[r];
    const double* wg = w + std::size_t{group[r]} * terms;
    const std::int64_t* ix = index + std::size_t(slot[r]) * stride;
    for (std::size_t v = 0; v < stride; ++v) {
      const double wv = wg[ix[v]];
      num[v] += wv * qr;
      den[v] += wv;
    }
  }
}

// AVX-512: a group's distinct weights (at most 48) sit in up to six registers and every lane picks
// its weight with two-source permutes; gathers from memory are several times slower on the CPUs
// we measured.
template <std::size_t Blocks, std::size_t Regs>
[[gnu::target("avx512f,avx512dq,avx512vl,avx2,fma")]] void gathered_rows_fixed512(
    const double* w, std::size_t terms, const std::uint32_t* group, const std::int32_t* slot,
    const std::int64_t* index, const double* q, std::size_t n, double* num, double* den) {
  constexpr std::size_t kStride = 8 * Blocks;
  __m512d sn[Blocks];
  __m512d sd[Blocks];
  for (std::size_t b = 0; b < Blocks; ++b) {
    sn[b] = _mm512_loadu_pd(num + 8 * b);
    sd[b] = _mm512_loadu_pd(den + 8 * b);
  }
  const __m512i sixteen = _mm512_set1_epi64(16);
  const __m512i thirty_two = _mm512_set1_epi64(32);
  for (std::size_t r = 0; r < n; ++r) {
    const __m512d qr = _mm512_set1_pd(q[r]);
    const double* wg = w + std::size_t{group[r]} * terms;
    __m512d f[Regs];
    for (std::size_t i = 0; i < Regs; ++i)
      f[i] = _mm512_loadu_pd(wg + 8 * i);
    const std::int64_t* ix = index + std::size_t(slot[r]) * kStride;
    for (std::size_t b = 0; b < Blocks; ++b) {
      const __m512i i = _mm512_loadu_si512(ix + 8 * b);
      __m512d wv;
      if constexpr (Regs == 1) {
        wv = _mm512_permutexvar_pd(i, f[0]);
      } else {
        wv = _mm512_permutex2var_pd(f[0], i, f[1]);
      }
      if constexpr (Regs >= 3) {
        __m512d hi;
        if constexpr (Regs == 3) {
          hi = _mm512_permutexvar_pd(i, f[2]);
        } else {
          hi = _mm512_permutex2var_pd(f[2], i, f[3]);
        }
        wv = _mm512_mask_blend_pd(_mm512_cmpge_epi64_mask(i, sixteen), wv, hi);
      }
      if constexpr (Regs >= 5) {
        __m512d top;
        if constexpr (Regs == 5) {
          top = _mm512_permutexvar_pd(i, f[4]);
        } else {
          top = _mm512_permutex2var_pd(f[4], i, f[5]);
        }
        wv = _mm512_mask_blend_pd(_mm512_cmpge_epi64_mask(i, thirty_two), wv, top);
      }
      sn[b] = _mm512_add_pd(sn[b], _mm512_mul_pd(wv, qr));
      sd[b] = _mm512_add_pd(sd[b], wv);
    }
  }
  for (std::size_t b = 0; b < Blocks; ++b) {
    _mm512_storeu_pd(num + 8 * b, sn[b]);
    _mm512_storeu_pd(den + 8 * b, sd[b]);
  }
}

template <std::size_t Blocks>
bool gathered_rows_regs512(const double* w, std::size_t terms, const std::uint32_t* group,
                           const std::int32_t* slot, const std::int64_t* index, const double* q,
                           std::size_t n, double* num, double* den) {
  switch (terms / 8) {
    case 1:
      gathered_rows_fixed512<Blocks, 1>(w, terms, group, slot, index, q, n, num, den);
      return true;
    case 2:
      gathered_rows_fixed512<Blocks, 2>(w, terms, group, slot, index, q, n, num, den);
      return true;
    case 3:
      gathered_rows_fixed512<Blocks, 3>(w, terms, group, slot, index, q, n, num, den);
      return true;
    case 4:
      gathered_rows_fixed512<Blocks, 4>(w, terms, group, slot, index, q, n, num, den);
      return true;
    case 5:
      gathered_rows_fixed512<Blocks, 5>(w, terms, group, slot, index, q, n, num, den);
      return true;
    case 6:
      gathered_rows_fixed512<Blocks, 6>(w, terms, group, slot, index, q, n, num, den);
      return true;
    default:
      return false;
  }
}

[[gnu::target("avx512f,avx512dq,avx512vl,avx2,fma")]] void inverse_power_simd512(const double* x,
                                                                                 double* w,
                                                                                 std::size_t n,
                                                                                 int l) {
  for (std::size_t r = 0; r < n; r += 8) {
    const std::size_t left = n - r;
    const __mmask8 active = left >= 8 ? __mmask8(0xFF) : __mmask8((1u << left) - 1);
    const __m512d xs = _mm512_mask_loadu_pd(_mm512_set1_pd(1.0), active, x + r);
    __m512d p = l % 2 == 1 ? _mm512_sqrt_pd(xs) : xs;
    for (int i = l % 2 == 0 ? 1 : 0; i < l / 2; ++i)
      p = _mm512_mul_pd(p, xs);
    _mm512_mask_storeu_pd(w + r, active, _mm512_div_pd(_mm512_set1_pd(1.0), p));
  }
}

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
    case Isa::kAvx512:
      return "avx512";
    case Isa::kAvx2:
      return "avx2";
    case Isa::kBaseline:
      return "baseline";
  }
  return "baseline";
}

Power Power::of(double lambda) noexcept {
  Power p;
  p.lambda = lambda;
  if (lambda == std::floor(lambda) && lambda >= 1 && lambda <= 64) p.integer = int(lambda);
  return p;
}

void accumulate_squares(Isa isa, double* acc, const double* c, double o, std::size_t n) noexcept {
  switch (isa) {
    case Isa::kAvx512:
      return accumulate_avx512(acc, c, o, n);
    case Isa::kAvx2:
      return accumulate_avx2(acc, c, o, n);
    case Isa::kBaseline:
      return accumulate_baseline(acc, c, o, n);
  }
}

void add_action_square(Isa isa, const double* base, const double* a, double av, double* x,
                       std::size_t n) noexcept {
  switch (isa) {
    case Isa::kAvx512:
      return add_action_avx512(base, a, av, x, n);
    case Isa::kAvx2:
      return add_action_avx2(base, a, av, x, n);
    case Isa::kBaseline:
      return add_action_baseline(base, a, av, x, n);
  }
}

ShepardSums shepard(Isa isa, const double* x, const double* b, std::size_t n, Power p) noexcept {
  switch (isa) {
    case Isa::kAvx512:
      return shepard512<false>(x, nullptr, 0.0, b, n, p);
    case Isa::kAvx2:
      return shepard256<false>(x, nullptr, 0.0, b, n, p);
    case Isa::kBaseline:
      break;
  }
  return shepard_baseline(x, b, n, p);
}

ShepardSums shepard_action(Isa isa, const double* base, const double* a, double av, const double* b,
                           std::size_t n, Power p) noexcept {
  switch (isa) {
    case Isa::kAvx512:
      return shepard512<true>(base, a, av, b, n, p);
    case Isa::kAvx2:
      return shepard256<true>(base, a, av, b, n, p);
    case Isa::kBaseline:
      break;
  }
  return shepard_action_baseline(base, a, av, b, n, p);
}

void inverse_power(Isa isa, const double* x, double* w, std::size_t n, Power p) noexcept {
  switch (isa) {
    case Isa::kAvx512:
      // Explicit SIMD: the integer-power loop keeps the compiler from vectorising the scalar one.
      if (p.integer != 0) return inverse_power_simd512(x, w, n, p.integer);
      return inverse_power_avx512(x, w, n, p);
    case Isa::kAvx2:
      return inverse_power_avx2(x, w, n, p);
    case Isa::kBaseline:
      return inverse_power_baseline(x, w, n, p);
  }
}

double dot(Isa isa, const double* w, const double* q, std::size_t n) noexcept {
  switch (isa) {
    case Isa::kAvx512:
      return dot_avx512(w, q, n);
    case Isa::kAvx2:
      return dot_avx2(w, q, n);
    case Isa::kBaseline:
      break;
  }
  return dot_baseline(w, q, n);
}

}  // namespace ethoarena::five::kernels

namespace ethoarena::five::kernels {

void action_rows(Isa isa, const double* base, const double* a, const double* av, std::size_t stride,
                 std::size_t n, Power p, double* w, double* den, unsigned char* row_hit) noexcept {
  if (p.integer != 0 && stride % 4 == 0) {
    if (isa == Isa::kAvx512 && stride % 8 == 0) {
      return action_rows_simd512(base, a, av, stride, n, p.integer, w, den, row_hit);
    }
    if (isa != Isa::kBaseline) {
      return action_rows_simd256(base, a, av, stride, n, p.integer, w, den, row_hit);
    }
  }
  action_rows_body(base, a, av, stride, n, p, w, den, row_hit);
}

void accumulate_rows(Isa isa, const double* w, const double* q, std::size_t n, std::size_t stride,
                     double* acc) noexcept {
  if (isa != Isa::kBaseline) return accumulate_rows_simd256(w, q, n, stride, acc);
  accumulate_rows_body(w, q, n, stride, acc);
}

void gathered_rows(Isa isa, const double* w, std::size_t terms, const std::uint32_t* group,
                   const std::int32_t* slot, const std::int64_t* index, const double* q,
                   std::size_t n, std::size_t stride, double* num, double* den) noexcept {
  if (isa == Isa::kAvx512 && terms % 8 == 0) {
    bool done = false;
    switch (stride) {
      case 8:
        done = gathered_rows_regs512<1>(w, terms, group, slot, index, q, n, num, den);
        break;
      case 16:
        done = gathered_rows_regs512<2>(w, terms, group, slot, index, q, n, num, den);
        break;
      case 24:
        done = gathered_rows_regs512<3>(w, terms, group, slot, index, q, n, num, den);
        break;
      case 32:
        done = gathered_rows_regs512<4>(w, terms, group, slot, index, q, n, num, den);
        break;
      default:
        break;
    }
    if (done) return;
  }
  gathered_rows_body(w, terms, group, slot, index, q, n, stride, num, den);
}

double inverse_power_of(double x, Power p) noexcept {
  return inv_pow(x, p);
}

ShepardSums shepard_ordered(const double* base, const double* a, double av, const double* b,
                            std::size_t n, Power p) noexcept {
  ShepardSums s;
  for (std::size_t r = 0; r < n; ++r) {
    const double t = a[r] - av;
    const double x = base[r] + (t == t ? t * t : 0.0);
    if (x == 0) {
      s.hit_sum += b[r];
      s.hits += 1.0;
    } else {
      const double w = inv_pow(x, p);
      s.num += w * b[r];
      s.den += w;
    }
  }
  return s;
}

void normalised_weights(Isa isa, const double* x, double* w, std::size_t n, Power p) noexcept {
  if (std::any_of(x, x + n, [](double v) { return v == 0; })) {
    for (std::size_t k = 0; k < n; ++k)
      w[k] = x[k] == 0 ? 1.0 : 0.0;
    return;
  }
  inverse_power(isa, x, w, n, p);
  double sum = 0;
  for (std::size_t k = 0; k < n; ++k)
    sum += w[k];
  if (sum == 0 || std::isnan(sum)) {
    std::fill(w, w + n, std::numeric_limits<double>::quiet_NaN());
    return;
  }
  for (std::size_t k = 0; k < n; ++k)
    w[k] /= sum;
}

}  // namespace ethoarena::five::kernels
