#pragma once
/// @file
/// FIVE's reasoning kernels, public so that models built on FIVE (FRIQ's Q model in core/friq)
/// use them instead of writing their own: squared-distance accumulation, Shepard sums and
/// normalised weights over structure-of-arrays rule caches, plus rule-major kernels for models
/// whose rules share one action grid. Each kernel is compiled three times (AVX-512, AVX2+FMA,
/// baseline x86-64) and the caller picks a version at run time (`isa_for`, `detected_isa`). FP
/// contraction is off for these kernels, so the squared distances are bit-identical across
/// versions and to five::reference (docs/five.md, "Kernels"). A translation unit that combines
/// kernel results and must stay bit-identical across compilers should be compiled with
/// `-ffp-contract=off` too.
///
/// All pointers are raw arrays of `n` (or `n * stride`) doubles owned by the caller; the kernels
/// allocate nothing and never throw.

#include <cstddef>
#include <cstdint>

namespace ethoarena::five {

/// Which compiled version of the kernels runs. Requests the CPU cannot run fall back to the best
/// one it can; all versions give bit-identical results. (An rsqrt14 + Newton variant of the
/// Shepard step was measured slower than sqrt + division on this machine and is not offered.)
enum class Kernel { kAuto, kBaseline, kAvx2, kAvx512 };

}  // namespace ethoarena::five

namespace ethoarena::five::kernels {

enum class Isa { kBaseline, kAvx2, kAvx512 };

/// The best ISA this CPU supports.
[[nodiscard]] Isa detected_isa() noexcept;
/// `wanted` if the CPU supports it, else the best supported one below it.
[[nodiscard]] Isa usable_isa(Isa wanted) noexcept;
[[nodiscard]] const char* isa_name(Isa isa) noexcept;
/// The ISA a public Kernel choice runs with (kAuto: detected_isa()).
[[nodiscard]] inline Isa isa_for(Kernel k) noexcept {
  switch (k) {
    case Kernel::kBaseline:
      return usable_isa(Isa::kBaseline);
    case Kernel::kAvx2:
      return usable_isa(Isa::kAvx2);
    case Kernel::kAvx512:
      return usable_isa(Isa::kAvx512);
    case Kernel::kAuto:
      break;
  }
  return detected_isa();
}

/// Shepard exponent lambda; `integer` (1..64) selects repeated multiplication, 0 = std::pow.
struct Power {
  double lambda = 1;
  int integer = 0;
  [[nodiscard]] static Power of(double lambda) noexcept;
};

struct ShepardSums {
  double num = 0;      ///< sum of w*b over rules with x > 0
  double den = 0;      ///< sum of w over rules with x > 0
  double hit_sum = 0;  ///< sum of b over rules with x == 0
  double hits = 0;     ///< number of rules with x == 0
};

/// acc[r] += (c[r] - o)^2, or nothing where c[r] is NaN.
void accumulate_squares(Isa isa, double* acc, const double* c, double o, std::size_t n) noexcept;
/// x[r] = base[r] + (a[r] - av)^2 (a[r] NaN: base[r]).
void add_action_square(Isa isa, const double* base, const double* a, double av, double* x,
                       std::size_t n) noexcept;
/// Shepard sums of squared distances x (w = x^(-lambda/2)).
[[nodiscard]] ShepardSums shepard(Isa isa, const double* x, const double* b, std::size_t n,
                                  Power p) noexcept;
/// The same on x[r] = base[r] + (a[r] - av)^2, without storing x.
[[nodiscard]] ShepardSums shepard_action(Isa isa, const double* base, const double* a, double av,
                                         const double* b, std::size_t n, Power p) noexcept;
/// w[r] = x[r]^(-lambda/2) (x == 0 -> +Inf).
void inverse_power(Isa isa, const double* x, double* w, std::size_t n, Power p) noexcept;
/// dy/dq_r from squared distances x (n values, into w): 1 for each exact hit (x == 0) and 0
/// elsewhere when there is one, else x^(-lambda/2) normalised to sum 1; all NaN when that sum is 0
/// or NaN. The one weight step of Reasoner::weights and friq::QModel::weights.
void normalised_weights(Isa isa, const double* x, double* w, std::size_t n, Power p) noexcept;
/// sum of w[r]*q[r] (blocked, vectorised).
[[nodiscard]] double dot(Isa isa, const double* w, const double* q, std::size_t n) noexcept;

// Rule-major kernels for models whose actions form one shared grid (friq::QModel): one row of
// `stride` action lanes per rule (stride a multiple of 4, padded lanes have av = NaN). Every sum
// runs over the rules in order, one running sum per action, so cached, cold and single-action
// results agree bit for bit whatever the ISA.

/// For rules r in [0, n): x = base[r] + (a[r] - av[v])^2 (NaN term: 0); w[r*stride+v] = 0 where
/// x == 0 (exact hit), else x^(-lambda/2); den[v] += w in rule order; row_hit[r] = any x == 0.
void action_rows(Isa isa, const double* base, const double* a, const double* av, std::size_t stride,
                 std::size_t n, Power p, double* w, double* den, unsigned char* row_hit) noexcept;
/// acc[v] += w[r*stride+v] * q[r] for r in [0, n), in rule order.
void accumulate_rows(Isa isa, const double* w, const double* q, std::size_t n, std::size_t stride,
                     double* acc) noexcept;
/// Rule-order sums over weights shared within state groups: rule r's weight in lane v is
/// w[group[r] * terms + index[slot[r] * stride + v]] (no exact hits among them); num[v] += w * q[r]
/// and den[v] += w in rule order, the same sums as action_rows followed by accumulate_rows.
void gathered_rows(Isa isa, const double* w, std::size_t terms, const std::uint32_t* group,
                   const std::int32_t* slot, const std::int64_t* index, const double* q,
                   std::size_t n, std::size_t stride, double* num, double* den) noexcept;
/// x^(-lambda/2) exactly as the kernels compute it.
[[nodiscard]] double inverse_power_of(double x, Power p) noexcept;
/// Shepard sums in rule order (scalar), the single-action counterpart of action_rows.
[[nodiscard]] ShepardSums shepard_ordered(const double* base, const double* a, double av,
                                          const double* b, std::size_t n, Power p) noexcept;

}  // namespace ethoarena::five::kernels
