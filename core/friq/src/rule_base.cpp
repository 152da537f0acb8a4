#include "ethoarena/friq/rule_base.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <cmath>

#include "ethoarena/common/error.hpp"
#include "ethoarena/common/staged_output.hpp"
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

RuleBase parse_rule_base(std::string_view text, std::size_t antecedents,
                         const std::string& file_name) {
  RuleBase rules(antecedents);
  bool have_rows = false;
  bool header_allowed = true;
  int line_no = 0;
  std::size_t pos = 0;
  while (pos <= text.size()) {
    const std::size_t end = std::min(text.find('\n', pos), text.size());
    std::string_view line = text.substr(pos, end - pos);
    pos = end + 1;
    ++line_no;
    if (const auto hash = line.find('#'); hash != std::string_view::npos)
      line = line.substr(0, hash);
    std::vector<std::string_view> tokens;
    std::size_t i = 0;
    while (i < line.size()) {
      while (i < line.size() &&
             (line[i] == ' ' || line[i] == '\t' || line[i] == ',' || line[i] == '\r'))
        ++i;
      std::size_t j = i;
      while (j < line.size() &&
             !(line[j] == ' ' || line[j] == '\t' || line[j] == ',' || line[j] == '\r'))
        ++j;
      if (j > i) tokens.push_back(line.substr(i, j - i));
      i = j;
    }
    if (tokens.empty()) {
      if (end == text.size()) break;
      continue;
    }
    const SourceLocation where{file_name, line_no};
    std::vector<double> values;
    bool numeric = true;
    for (const auto token : tokens) {
      double v = 0;
      const auto [ptr, ec] = std::from_chars(token.data(), token.data() + token.size(), v);
      if (ec != std::errc{} || ptr != token.data() + token.size()) {
        numeric = false;
        break;
      }
      values.push_back(v);
    }
    if (!numeric) {
      if (header_allowed && !have_rows) {  // a header line of column names
        header_allowed = false;
        if (antecedents != 0 && tokens.size() != antecedents + 1) {
          throw Error(ErrorCategory::kValidation, where,
                      fmt::format("header has {} columns, expected {} antecedents and q",
                                  tokens.size(), antecedents));
        }
        continue;
      }
      throw Error(ErrorCategory::kParse, where, "expected numbers (antecedents then q)");
    }
    if (rules.antecedent_count() == 0) {
      if (values.size() < 2)
        throw Error(ErrorCategory::kParse, where, "a rule needs antecedents and q");
      rules = RuleBase(values.size() - 1);
    }
    if (values.size() != rules.antecedent_count() + 1) {
      throw Error(
          ErrorCategory::kValidation, where,
          fmt::format("rule has {} values, expected {} ({} antecedents and q)", values.size(),
                      rules.antecedent_count() + 1, rules.antecedent_count()));
    }
    for (std::size_t d = 0; d < values.size(); ++d) {
      if (!std::isfinite(values[d]) && !(d + 1 < values.size() && std::isnan(values[d]))) {
        throw Error(ErrorCategory::kNumeric, where,
                    "q must be finite and antecedents finite or NaN");
      }
    }
    rules.append(std::span(values).first(values.size() - 1), values.back());
    have_rows = true;
    header_allowed = false;
    if (end == text.size()) break;
  }
  return rules;
}

RuleBase load_rule_base(const std::string& path, std::size_t antecedents) {
  return parse_rule_base(read_file(path), antecedents, path);
}

std::string format_rule_base_csv(const RuleBase& rules, const Problem& problem) {
  std::string out;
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

}  // namespace ethoarena::friq
