#include "ethoarena/friq/rule_base.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "ethoarena/common/error.hpp"
#include "ethoarena/common/staged_output.hpp"
#include "ethoarena/five/rule_table.hpp"
#include "ethoarena/friq/problem.hpp"

namespace ethoarena::friq {

void RuleBase::append(std::span<const double> antecedents, double q) {
  insert(size(), antecedents, q);
}

void RuleBase::insert(std::size_t k, std::span<const double> antecedents, double q) {
  if (antecedents.size() != antecedents_) {
    throw Error(ErrorCategory::kValidation, fmt::format("rule has {} antecedents, the rule base {}",
                                                        antecedents.size(), antecedents_));
  }
  if (k > size()) throw Error(ErrorCategory::kValidation, "rule index out of range");
  const auto at = data_.begin() + static_cast<std::ptrdiff_t>(k * (antecedents_ + 1));
  std::vector<double> row(antecedents.begin(), antecedents.end());
  row.push_back(q);
  data_.insert(at, row.begin(), row.end());
}

void RuleBase::erase(std::size_t k) {
  if (k >= size()) throw Error(ErrorCategory::kValidation, "rule index out of range");
  const auto at = data_.begin() + static_cast<std::ptrdiff_t>(k * (antecedents_ + 1));
  data_.erase(at, at + static_cast<std::ptrdiff_t>(antecedents_ + 1));
}

std::size_t RuleBase::find(std::span<const double> antecedents) const {
  const std::size_t n = size();
  for (std::size_t k = 0; k < n; ++k) {
    if (std::equal(antecedents.begin(), antecedents.end(), this->antecedents(k).begin())) return k;
  }
  return n;
}

namespace {

RuleBase from_table(const five::RuleTable& table) {
  RuleBase rules(table.columns == 0 ? 0 : table.columns - 1);
  for (std::size_t r = 0; r < table.rows(); ++r) {
    const std::span<const double> row(table.values.data() + r * table.columns, table.columns);
    rules.append(row.first(table.columns - 1), row.back());
  }
  return rules;
}

/// Every antecedent NaN or inside its dimension's universe, reported at the rule's file:line.
void check_universes(const five::RuleTable& table, const Problem& problem) {
  for (std::size_t r = 0; r < table.rows(); ++r) {
    for (std::size_t d = 0; d + 1 < table.columns; ++d) {
      const double v = table.at(r, d);
      const auto& u = problem.dimension(d).universe;
      if (!std::isnan(v) && !(v >= u.front() && v <= u.back())) {
        throw Error(ErrorCategory::kNumeric, table.where(r),
                    fmt::format("{} = {} is outside the universe [{}, {}] of {}",
                                problem.dimension(d).name, v, u.front(), u.back(), problem.name));
      }
    }
  }
}

}  // namespace

RuleBase parse_rule_base(std::string_view text, std::size_t antecedents,
                         const std::string& file_name) {
  return from_table(
      five::parse_rule_table(text, file_name, antecedents == 0 ? 0 : antecedents + 1));
}

RuleBase load_rule_base(const std::string& path, std::size_t antecedents) {
  return from_table(five::load_rule_table(path, antecedents == 0 ? 0 : antecedents + 1));
}

RuleBase parse_rule_base(std::string_view text, const Problem& problem,
                         const std::string& file_name) {
  const auto table = five::parse_rule_table(text, file_name, problem.antecedent_count() + 1);
  check_universes(table, problem);
  return from_table(table);
}

RuleBase load_rule_base(const std::string& path, const Problem& problem) {
  const auto table = five::load_rule_table(path, problem.antecedent_count() + 1);
  check_universes(table, problem);
  return from_table(table);
}

std::string format_rule_base_csv(const RuleBase& rules, const Problem& problem) {
  std::string out = "# environment: " + problem.name + "\n";
  for (std::size_t d = 0; d < problem.antecedent_count(); ++d)
    out += problem.dimension(d).name + ",";
  out += "q\n";
  for (std::size_t k = 0; k < rules.size(); ++k) {
    for (const double v : rules.antecedents(k))
      out += fmt::format("{:.17g},", v);
    out += fmt::format("{:.17g}\n", rules.q(k));
  }
  return out;
}

std::string format_rule_base_text(const RuleBase& rules) {
  std::string out;
  for (std::size_t k = 0; k < rules.size(); ++k) {
    for (const double v : rules.antecedents(k))
      out += fmt::format("{:.18f} ", v);
    out += fmt::format("{:.18f} \n", rules.q(k));
  }
  return out;
}

std::string label_of(const Problem& problem, std::size_t d, double v) {
  const Dimension& dim = problem.dimension(d);
  if (std::isnan(v)) return "x";
  for (std::size_t i = 0; i < dim.values.size() && i < dim.labels.size(); ++i) {
    if (std::abs(dim.values[i] - v) < 1e-6) return dim.labels[i];
  }
  return fmt::format("{:g}", v);
}

std::string format_rule_base_human(const RuleBase& rules, const Problem& problem) {
  std::string out = "R#";
  for (std::size_t d = 0; d < problem.antecedent_count(); ++d) {
    out += fmt::format(" {:>6}", problem.dimension(d).name);
  }
  out += fmt::format(" {:>12}\n", "q");
  for (std::size_t k = 0; k < rules.size(); ++k) {
    out += fmt::format("{:<2}", k + 1);
    for (std::size_t d = 0; d < rules.antecedent_count(); ++d) {
      out += fmt::format(" {:>6}", label_of(problem, d, rules.antecedents(k)[d]));
    }
    out += fmt::format(" {:>12.2f}\n", rules.q(k));
  }
  return out;
}

std::optional<std::string> rule_base_environment(std::string_view text) {
  constexpr std::string_view kKey = "# environment:";
  std::size_t pos = 0;
  for (int line = 0; line < 100 && pos < text.size(); ++line) {
    const std::size_t end = std::min(text.find('\n', pos), text.size());
    std::string_view l = text.substr(pos, end - pos);
    pos = end + 1;
    while (!l.empty() && (l.back() == '\r' || l.back() == ' ' || l.back() == '\t'))
      l.remove_suffix(1);
    if (l.empty()) continue;
    if (l.front() != '#') break;  // only the leading comment block
    if (l.substr(0, kKey.size()) == kKey) {
      std::string_view id = l.substr(kKey.size());
      while (!id.empty() && (id.front() == ' ' || id.front() == '\t'))
        id.remove_prefix(1);
      if (!id.empty() && id.size() <= 128) return std::string(id);
    }
  }
  return std::nullopt;
}

std::optional<std::string> rule_base_environment_of(const std::string& path) {
  return rule_base_environment(read_file(path, std::uintmax_t{1} << 30));
}

}  // namespace ethoarena::friq
