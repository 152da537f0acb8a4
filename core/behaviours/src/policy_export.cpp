#include "ethoarena/behaviours/policy_export.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <system_error>

#include "ethoarena/common/error.hpp"
#include "ethoarena/common/svg.hpp"
#include "ethoarena/friq/q_function.hpp"
#include "ethoarena/friq/registry.hpp"

namespace ethoarena::behaviours {

namespace {

// One Triangle term per grid value: core at the value, feet at the neighbours (mirrored at the
// ends), named by the grid's label.
five::Variable input_variable(const friq::Dimension& dim) {
  five::Variable v;
  v.name = dim.name;
  v.min = dim.universe.front();
  v.max = dim.universe.back();
  const auto& g = dim.values;
  for (std::size_t i = 0; i < g.size(); ++i) {
    const double left = i > 0 ? g[i - 1] : g[i] - (g.size() > 1 ? g[1] - g[0] : 1.0);
    const double right =
        i + 1 < g.size() ? g[i + 1] : g[i] + (g.size() > 1 ? g[i] - g[i - 1] : 1.0);
    const std::string name = i < dim.labels.size() ? dim.labels[i] : fmt::format("v{}", i);
    v.terms.push_back({name, five::Term::Shape::kTriangle, {left, g[i], right}});
  }
  // FRIQ's universe (uniformly spaced) and constant scaling: FIVE measures as the learner did.
  if (dim.universe.size() > 1) v.points = dim.universe.size();
  v.scaling = dim.steepness;
  return v;
}

five::Variable output_variable(const friq::Dimension& dim) {
  five::Variable v;
  v.name = dim.name;
  v.min = *std::min_element(dim.values.begin(), dim.values.end());
  v.max = *std::max_element(dim.values.begin(), dim.values.end());
  for (std::size_t i = 0; i < dim.values.size(); ++i) {
    const std::string name = i < dim.labels.size() ? dim.labels[i] : fmt::format("v{}", i);
    v.terms.push_back({name, five::Term::Shape::kConstant, {dim.values[i]}});
  }
  return v;
}

// The term of `v` whose core is `x` (the grid value); rules only sit on grid values.
std::size_t term_at(const five::Variable& v, double x) {
  std::size_t best = 0;
  for (std::size_t i = 1; i < v.terms.size(); ++i) {
    if (std::abs(v.terms[i].core() - x) < std::abs(v.terms[best].core() - x)) best = i;
  }
  return best;
}

}  // namespace

five::LinguisticRuleBase policy_rule_base(const friq::Problem& problem,
                                          const friq::RuleBase& rules) {
  if (rules.empty()) throw Error(ErrorCategory::kValidation, "the rule base has no rules");
  const friq::QModel model = friq::make_q_model(problem, rules);
  five::LinguisticRuleBase rb;
  rb.name = problem.action.name;
  for (const auto& dim : problem.states)
    rb.inputs.push_back(input_variable(dim));
  rb.outputs.push_back(output_variable(problem.action));
  const std::size_t n = problem.state_count();
  // Every point of the state grid with the greedy action of the learned Q there.
  std::size_t points = 1;
  for (const auto& dim : problem.states) {
    points *= dim.values.size();
    if (points > kMaxPolicyPoints) {
      throw Error(ErrorCategory::kValidation,
                  fmt::format("{}: the state grid has more than {} points", problem.name,
                              kMaxPolicyPoints));
    }
  }
  std::vector<std::vector<double>> grid;
  std::vector<std::size_t> greedy;
  for (std::size_t p = 0; p < points; ++p) {
    std::vector<double> state(n);
    five::LinguisticRule rule;
    for (std::size_t d = 0, rest = p; d < n; ++d) {
      const auto& values = problem.states[n - 1 - d].values;
      state[n - 1 - d] = values[rest % values.size()];
      rest /= values.size();
    }
    for (std::size_t d = 0; d < n; ++d)
      rule.antecedents.emplace_back(term_at(rb.inputs[d], state[d]));
    greedy.push_back(model.best_action(state));
    rule.consequents.emplace_back(greedy.back());
    rb.rules.push_back(std::move(rule));
    grid.push_back(std::move(state));
  }
  // Drop every rule the others already imply: the compiled policy must still conclude, at every
  // grid point, a level nearer to that point's greedy level than to any other.
  const auto& levels = problem.action.values;
  const auto faithful = [&](const five::LinguisticRuleBase& candidate) {
    const five::Reasoner reasoner = candidate.compile(0);
    for (std::size_t p = 0; p < grid.size(); ++p) {
      const double y = reasoner.conclude(grid[p]);
      if (!std::isfinite(y)) return false;
      std::size_t nearest = 0;
      for (std::size_t i = 1; i < levels.size(); ++i) {
        if (std::abs(levels[i] - y) < std::abs(levels[nearest] - y)) nearest = i;
      }
      if (nearest != greedy[p]) return false;
    }
    return true;
  };
  // First widen rules: an antecedent the conclusion does not depend on becomes "don't care"
  // (and rules that then say the same are merged); then drop rules the others imply.
  for (std::size_t k = 0; k < rb.rules.size(); ++k) {
    for (std::size_t d = 0; d < n; ++d) {
      if (!rb.rules[k].antecedents[d]) continue;
      const auto named =
          std::count_if(rb.rules[k].antecedents.begin(), rb.rules[k].antecedents.end(),
                        [](const auto& a) { return a.has_value(); });
      if (named == 1) break;  // a rule keeps at least one condition
      five::LinguisticRuleBase candidate = rb;
      candidate.rules[k].antecedents[d].reset();
      const five::LinguisticRule wide = candidate.rules[k];
      for (std::size_t j = candidate.rules.size(); j-- > 0;) {
        if (j == k) continue;
        const auto& r = candidate.rules[j];
        bool covered = r.consequents == wide.consequents;
        for (std::size_t i = 0; covered && i < n; ++i)
          covered = !wide.antecedents[i] || wide.antecedents[i] == r.antecedents[i];
        if (covered)
          candidate.rules.erase(candidate.rules.begin() + static_cast<std::ptrdiff_t>(j));
      }
      if (faithful(candidate)) {
        const auto at = std::find(candidate.rules.begin(), candidate.rules.end(), wide);
        k = static_cast<std::size_t>(at - candidate.rules.begin());
        rb = std::move(candidate);
      }
    }
  }
  for (std::size_t k = rb.rules.size(); k-- > 0;) {
    if (rb.rules.size() == 1) break;
    five::LinguisticRuleBase candidate = rb;
    candidate.rules.erase(candidate.rules.begin() + static_cast<std::ptrdiff_t>(k));
    if (faithful(candidate)) rb = std::move(candidate);
  }
  return rb;
}

std::string readable_rules(const five::LinguisticRuleBase& policy) {
  std::string out;
  for (const auto& r : policy.rules) {
    std::string line = "IF ";
    for (std::size_t i = 0; i < policy.inputs.size(); ++i) {
      if (!r.antecedents[i]) continue;
      line += fmt::format("{}{} is {}", line.size() > 3 ? " AND " : "", policy.inputs[i].name,
                          policy.inputs[i].terms[*r.antecedents[i]].name);
    }
    const auto& out_var = policy.outputs.at(0);
    line += fmt::format(" THEN {} is {}", out_var.name, out_var.terms[*r.consequents.at(0)].name);
    out += line + "\n";
  }
  return out;
}

std::string policy_fll(const five::LinguisticRuleBase& policy, const std::string& source) {
  return fmt::format(
             "# {}: a behaviour component learned by FRIQ-learning (ethoarena friq export).\n"
             "# Source: {}\n"
             "# Each rule is one state point of the learned rule base; its level is the greedy "
             "action of\n"
             "# the learned Q there. FIVE interpolates between them (docs/friq.md, \"Learned "
             "behaviour\n"
             "# components\").\n",
             policy.name, source) +
         five::to_fll(policy);
}

std::string policy_svg(const five::LinguisticRuleBase& policy) {
  const std::size_t n = policy.inputs.size();
  if (n != 2 && n != 3) {
    throw Error(ErrorCategory::kValidation,
                fmt::format("a policy plot needs 2 or 3 inputs, {} has {}", policy.name, n));
  }
  const five::Reasoner reasoner = policy.compile(0);
  const five::Variable& xv = policy.inputs[n - 2];
  const five::Variable& yv = policy.inputs[n - 1];
  const five::Variable* pv = n == 3 ? &policy.inputs[0] : nullptr;
  const five::Variable& out = policy.outputs[0];
  const std::size_t panels = pv ? pv->terms.size() : 1;
  constexpr double kW = 360, kH = 300, kMargin = 70, kCells = 30;
  svg::Canvas canvas(panels * (kW + kMargin) + kMargin, kH + 2 * kMargin + 30);
  canvas.text(kMargin, 24,
              fmt::format("{}: learned level (dark = {}, light = {})", policy.name,
                          out.terms.back().name, out.terms.front().name),
              15);
  const double lo = out.min, hi = out.max;
  for (std::size_t p = 0; p < panels; ++p) {
    const double x0 = kMargin + p * (kW + kMargin), y0 = kMargin + 10;
    if (pv) canvas.text(x0, y0 - 10, fmt::format("{} is {}", pv->name, pv->terms[p].name), 13);
    std::vector<double> in(n);
    if (pv) in[0] = pv->terms[p].core();
    for (int i = 0; i < kCells; ++i) {
      for (int j = 0; j < kCells; ++j) {
        const double x = xv.min + (xv.max - xv.min) * (i + 0.5) / kCells;
        const double y = yv.min + (yv.max - yv.min) * (j + 0.5) / kCells;
        in[n - 2] = x;
        in[n - 1] = y;
        const double level = reasoner.conclude(in);
        const double t = std::isfinite(level) ? std::clamp((level - lo) / (hi - lo), 0.0, 1.0) : 0;
        const int shade = static_cast<int>(std::lround(235 - 200 * t));
        const std::string colour = fmt::format("#{:02x}{:02x}{:02x}", shade, shade, 255);
        canvas.rect(x0 + kW * i / kCells, y0 + kH - kH * (j + 1) / kCells, kW / kCells + 0.5,
                    kH / kCells + 0.5, {.stroke = "none", .fill = colour});
      }
    }
    canvas.rect(x0, y0, kW, kH);
    const auto px = [&](double x) { return x0 + kW * (x - xv.min) / (xv.max - xv.min); };
    const auto py = [&](double y) { return y0 + kH - kH * (y - yv.min) / (yv.max - yv.min); };
    for (const auto& t : xv.terms) {
      if (t.core() < xv.min || t.core() > xv.max) continue;
      canvas.line(px(t.core()), y0 + kH, px(t.core()), y0 + kH + 5);
      canvas.text(px(t.core()), y0 + kH + 18, t.name, 10, "middle");
    }
    for (const auto& t : yv.terms) {
      if (t.core() < yv.min || t.core() > yv.max) continue;
      canvas.line(x0 - 5, py(t.core()), x0, py(t.core()));
      canvas.text(x0 - 8, py(t.core()) + 4, t.name, 10, "end");
    }
    canvas.text(x0 + kW / 2, y0 + kH + 36, xv.name, 12, "middle");
    canvas.text(x0 - 50, y0 + kH / 2, yv.name, 12, "middle", "black", -90);
    // Rules as markers at their point; a "don't care" axis is drawn as a line across the panel.
    for (const auto& r : policy.rules) {
      if (pv && r.antecedents[0] && *r.antecedents[0] != p) continue;
      const auto& ax = r.antecedents[n - 2];
      const auto& ay = r.antecedents[n - 1];
      const std::string label = out.terms[*r.consequents[0]].name;
      const svg::Style mark{.stroke = "black", .fill = "#ffcc00"};
      const svg::Style band{.stroke = "#ffcc00", .stroke_width = 3, .dash = "6,3"};
      if (ax && ay) {
        const double x = px(xv.terms[*ax].core()), y = py(yv.terms[*ay].core());
        canvas.circle(x, y, 4, mark);
        canvas.text(x + 6, y - 6, label, 10);
      } else if (ax) {
        const double x = px(xv.terms[*ax].core());
        canvas.line(x, y0, x, y0 + kH, band);
        canvas.text(x + 4, y0 + 12, label, 10);
      } else if (ay) {
        const double y = py(yv.terms[*ay].core());
        canvas.line(x0, y, x0 + kW, y, band);
        canvas.text(x0 + 4, y - 4, label, 10);
      } else {
        canvas.text(x0 + kW / 2, y0 + kH / 2, label + " everywhere", 12, "middle");
      }
    }
  }
  return canvas.str();
}

std::string first_line(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(ErrorCategory::kIo, fmt::format("cannot read {}", path.string()));
  std::string line(4096, '\0');
  in.read(line.data(), static_cast<std::streamsize>(line.size()));
  line.resize(static_cast<std::size_t>(in.gcount()));
  if (const auto nl = line.find_first_of("\r\n"); nl != std::string::npos) line.resize(nl);
  return line;
}

friq::Problem problem_for_columns(const std::string& header) {
  std::vector<std::string> columns;
  std::string cell;
  for (const char c : header + ",") {
    if (c == ',') {
      cell.erase(0, cell.find_first_not_of(" \t"));
      cell.erase(cell.find_last_not_of(" \t") + 1);
      columns.push_back(cell);
      cell.clear();
    } else {
      cell += c;
    }
  }
  if (!columns.empty() && columns.back() == "q") columns.pop_back();
  std::vector<std::string> matches;
  for (const auto& spec : friq::registered_envs()) {
    const friq::Problem p = friq::make_problem(spec.id);
    std::vector<std::string> names;
    for (std::size_t d = 0; d < p.antecedent_count(); ++d)
      names.push_back(p.dimension(d).name);
    if (names == columns) matches.emplace_back(spec.id);
  }
  if (matches.size() != 1) {
    std::string shown;
    for (const auto& c : columns)
      shown += (shown.empty() ? "" : ",") + c;
    throw Error(ErrorCategory::kValidation,
                fmt::format("{} environment(s) have the columns '{}' (give --env)", matches.size(),
                            shown.substr(0, 200)));
  }
  return friq::make_problem(matches.front());
}

}  // namespace ethoarena::behaviours
