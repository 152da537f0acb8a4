#include "ethoarena/five/plot.hpp"

#include <algorithm>

#include "ethoarena/common/error.hpp"
#include "ethoarena/common/staged_output.hpp"
#include "fmt/format.h"

namespace ethoarena::five {

namespace {

// Membership of a term on the universe (triangle/trapezoid as fuzzylite defines them).
double membership(const Term& t, double x) {
  const auto& p = t.params;
  switch (t.shape) {
    case Term::Shape::kTriangle:
      if (x < p[0] || x > p[2]) return 0;
      if (x == p[1]) return 1;
      if (x < p[1]) return (x - p[0]) / (p[1] - p[0]);
      return (p[2] - x) / (p[2] - p[1]);
    case Term::Shape::kTrapezoid:
      if (x < p[0] || x > p[3]) return 0;
      if (x >= p[1] && x <= p[2]) return 1;
      if (x < p[1]) return (x - p[0]) / (p[1] - p[0]);
      return (p[3] - x) / (p[3] - p[2]);
    case Term::Shape::kConstant:
      return x == p[0] ? 1.0 : 0.0;
  }
  return 0;
}

}  // namespace

svg::Chart partition_chart(const Variable& v) {
  svg::Chart chart;
  chart.title = v.name;
  const Universe u = v.universe();
  const auto& x = u.points();
  svg::Panel part{"fuzzy partition", v.name, "membership", {}, std::pair{0.0, 1.05}};
  svg::Panel scal{"scaling function", v.name, "s(x)", {}, std::nullopt};
  svg::Panel rec{"reconstructed partition (vague environment)",
                 v.name,
                 "membership",
                 {},
                 std::pair{0.0, 1.05}};
  for (const auto& t : v.terms) {
    if (t.shape == Term::Shape::kConstant) {  // a singleton: one stem
      part.series.push_back(
          svg::Series{t.name, {t.core(), t.core()}, {0.0, 1.0}, "", false, false});
      continue;
    }
    svg::Series s{t.name, x, {}, "", false, false};
    for (const double xi : x)
      s.y.push_back(membership(t, xi));
    part.series.push_back(std::move(s));
  }
  if (!v.singleton()) {
    const VagueEnvironment ve = v.vague_environment();
    svg::Series s{"s", x, ve.scaling(), "", false, false};
    for (auto& y : s.y)
      y = std::min(y, 1e6);  // keep Inf flanks drawable
    scal.series.push_back(std::move(s));
    for (const auto& t : v.terms) {
      rec.series.push_back(svg::Series{t.name, x, ve.membership(t.core()), "", false, false});
    }
  }
  chart.panels = {std::move(part), std::move(scal), std::move(rec)};
  return chart;
}

std::vector<std::filesystem::path> write_partition_plots(const LinguisticRuleBase& rb,
                                                         const std::filesystem::path& dir,
                                                         const OutputPolicy& policy) {
  if (rb.inputs.empty() && rb.outputs.empty()) {
    throw Error(ErrorCategory::kValidation,
                fmt::format("nothing to plot: rule base '{}' has no InputVariable or "
                            "OutputVariable",
                            rb.name));
  }
  StagedOutputDir out(dir, policy);
  std::vector<std::filesystem::path> files;
  auto one = [&](const Variable& v) {
    const std::string name = v.name + ".svg";
    svg::write_chart(partition_chart(v), out.path(name));
    files.push_back(dir / name);
  };
  for (const auto& v : rb.inputs)
    one(v);
  for (const auto& v : rb.outputs)
    one(v);
  out.commit();
  return files;
}

}  // namespace ethoarena::five
