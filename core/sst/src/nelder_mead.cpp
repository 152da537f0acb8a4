#include "ethoarena/sst/nelder_mead.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace ethoarena::sst {

NelderMeadResult nelder_mead(const std::function<double(const std::vector<double>&)>& f,
                             std::vector<double> x0, const NelderMeadOptions& o) {
  const std::size_t n = x0.size();
  auto clamp = [&](std::vector<double> x) {
    for (std::size_t i = 0; i < n; ++i) {
      if (i < o.lower.size()) x[i] = std::max(x[i], o.lower[i]);
      if (i < o.upper.size()) x[i] = std::min(x[i], o.upper[i]);
    }
    return x;
  };
  NelderMeadResult r;
  auto eval = [&](const std::vector<double>& x) {
    ++r.evaluations;
    return f(x);
  };
  std::vector<std::vector<double>> p{clamp(x0)};
  for (std::size_t i = 0; i < n; ++i) {
    std::vector<double> x = p[0];
    x[i] += o.initial_step;
    // Step inwards where the box ends.
    if (i < o.upper.size() && x[i] > o.upper[i]) x[i] = p[0][i] - o.initial_step;
    p.push_back(clamp(x));
  }
  std::vector<double> v;
  for (const auto& x : p)
    v.push_back(eval(x));
  std::vector<std::size_t> idx(n + 1);
  while (r.evaluations < o.max_evaluations) {
    std::iota(idx.begin(), idx.end(), 0);
    std::stable_sort(idx.begin(), idx.end(),
                     [&](std::size_t a, std::size_t b) { return v[a] < v[b]; });
    const std::size_t best = idx[0], worst = idx[n], second = idx[n - 1];
    double extent = 0;
    for (std::size_t k = 1; k <= n; ++k) {
      for (std::size_t i = 0; i < n; ++i)
        extent = std::max(extent, std::abs(p[idx[k]][i] - p[best][i]));
    }
    if (std::abs(v[worst] - v[best]) <= o.tolerance && extent <= o.tolerance) {
      r.converged = true;
      break;
    }
    std::vector<double> c(n, 0.0);
    for (std::size_t k = 0; k < n; ++k) {
      for (std::size_t i = 0; i < n; ++i)
        c[i] += p[idx[k]][i] / static_cast<double>(n);
    }
    auto along = [&](double t) {
      std::vector<double> x(n);
      for (std::size_t i = 0; i < n; ++i)
        x[i] = c[i] + t * (p[worst][i] - c[i]);
      return clamp(x);
    };
    const auto xr = along(-1.0);
    const double fr = eval(xr);
    if (fr < v[best]) {
      const auto xe = along(-2.0);
      const double fe = eval(xe);
      if (fe < fr) {
        p[worst] = xe, v[worst] = fe;
      } else {
        p[worst] = xr, v[worst] = fr;
      }
      continue;
    }
    if (fr < v[second]) {
      p[worst] = xr, v[worst] = fr;
      continue;
    }
    const bool outside = fr < v[worst];
    const auto xc = along(outside ? -0.5 : 0.5);
    const double fc = eval(xc);
    if (fc < (outside ? fr : v[worst])) {
      p[worst] = xc, v[worst] = fc;
      continue;
    }
    // Shrink towards the best point.
    for (std::size_t k = 1; k <= n; ++k) {
      const std::size_t j = idx[k];
      for (std::size_t i = 0; i < n; ++i)
        p[j][i] = p[best][i] + 0.5 * (p[j][i] - p[best][i]);
      p[j] = clamp(p[j]);
      v[j] = eval(p[j]);
    }
  }
  const auto it = std::min_element(v.begin(), v.end());
  r.x = p[static_cast<std::size_t>(it - v.begin())];
  r.value = *it;
  return r;
}

}  // namespace ethoarena::sst
