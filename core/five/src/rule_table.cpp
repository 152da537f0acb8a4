#include "ethoarena/five/rule_table.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <limits>

#include "ethoarena/common/error.hpp"
#include "ethoarena/common/staged_output.hpp"
#include "fmt/format.h"
#include "read_input.hpp"

namespace ethoarena::five {

namespace {

struct Field {
  std::string_view text;
  int column;
};

/// Blanks around and between fields (a carriage return included).
bool is_blank(char c) {
  return c == ' ' || c == '\t' || c == '\r';
}

std::vector<Field> fields(std::string_view line, bool comma) {
  std::vector<Field> out;
  std::size_t i = 0;
  if (comma) {
    while (true) {
      const std::size_t e = std::min(line.find(',', i), line.size());
      std::string_view f = line.substr(i, e - i);
      std::size_t lead = 0;
      while (lead < f.size() && is_blank(f[lead]))
        ++lead;
      f.remove_prefix(lead);
      while (!f.empty() && is_blank(f.back()))
        f.remove_suffix(1);
      out.push_back({f, int(i + lead) + 1});
      if (e == line.size()) break;
      i = e + 1;
    }
    return out;
  }
  while (i < line.size()) {
    while (i < line.size() && is_blank(line[i]))
      ++i;
    const std::size_t b = i;
    while (i < line.size() && !is_blank(line[i]))
      ++i;
    if (i > b) out.push_back({line.substr(b, i - b), int(b) + 1});
  }
  return out;
}

enum class Number { kOk, kNotANumber, kOutOfRange };

Number parse_number(std::string_view s, double& v) {
  if (s.empty()) {
    v = std::numeric_limits<double>::quiet_NaN();
    return Number::kOk;
  }
  if (s.front() == '+') s.remove_prefix(1);
  if (s == "NaN" || s == "nan" || s == "NAN") {
    v = std::numeric_limits<double>::quiet_NaN();
    return Number::kOk;
  }
  const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
  if (r.ptr != s.data() + s.size()) return Number::kNotANumber;
  if (r.ec == std::errc::result_out_of_range) return Number::kOutOfRange;
  return r.ec == std::errc() ? Number::kOk : Number::kNotANumber;
}

/// A column name: starts with a letter or '_' and is not a number ("nan", "inf", ...).
bool is_name(std::string_view s) {
  if (s.empty()) return false;
  const unsigned char c = static_cast<unsigned char>(s.front());
  if (!(std::isalpha(c) || c == '_')) return false;
  double ignored = 0;
  return parse_number(s, ignored) == Number::kNotANumber;
}

// Rule tables (last column a consequent, at least two columns) and observation tables (every
// column an input, NaN allowed everywhere, at least one column) share this reader.
RuleTable parse_table(std::string_view text, std::string_view file, std::size_t expected_columns,
                      bool has_consequent) {
  RuleTable t;
  t.file = std::string(file);
  int line_no = 0;
  std::size_t pos = 0;
  bool first_line = true;
  while (pos <= text.size()) {
    const std::size_t end = std::min(text.find('\n', pos), text.size());
    std::string_view line = text.substr(pos, end - pos);
    ++line_no;
    pos = end + 1;
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    const std::size_t hash = line.find('#');
    if (hash != std::string_view::npos) line = line.substr(0, hash);
    if (line.find_first_not_of(" \t\r") == std::string_view::npos) {
      if (end == text.size()) break;
      continue;
    }
    const bool comma = line.find(',') != std::string_view::npos;
    const auto f = fields(line, comma);
    const auto at = [&](int column) { return SourceLocation{t.file, line_no, column}; };
    const auto check_count = [&](std::size_t count, int column) {
      if (expected_columns != 0 && count != expected_columns) {
        throw Error(ErrorCategory::kValidation, at(column),
                    has_consequent
                        ? fmt::format("expected {} columns ({} antecedents and the consequent), "
                                      "found {}",
                                      expected_columns, expected_columns - 1, count)
                        : fmt::format("expected {} columns (one per input), found {}",
                                      expected_columns, count));
      }
      if (has_consequent && count < 2) {
        throw Error(ErrorCategory::kParse, at(1),
                    "expected at least two columns (antecedents and a consequent)");
      }
    };
    // A header is the first line when every field of it is a name; a number that does not parse
    // never makes a header.
    const bool names =
        std::all_of(f.begin(), f.end(), [](const Field& x) { return is_name(x.text); });
    if (first_line && names) {
      first_line = false;
      check_count(f.size(), f.back().column);
      for (const auto& x : f)
        t.names.emplace_back(x.text);
      t.columns = f.size();
      if (end == text.size()) break;
      continue;
    }
    first_line = false;
    if (t.columns == 0) {
      check_count(f.size(), f.back().column);
      t.columns = f.size();
    }
    if (f.size() != t.columns) {
      check_count(f.size(), f.back().column);
      throw Error(ErrorCategory::kParse, at(f.back().column),
                  fmt::format("expected {} values, found {}", t.columns, f.size()));
    }
    for (std::size_t i = 0; i < f.size(); ++i) {
      const bool consequent = has_consequent && i + 1 == f.size();
      double v = 0;
      switch (parse_number(f[i].text, v)) {
        case Number::kOk:
          break;
        case Number::kOutOfRange:
          throw Error(ErrorCategory::kNumeric, at(f[i].column),
                      fmt::format("number '{}' is outside the range of a double", f[i].text));
        case Number::kNotANumber:
          throw Error(ErrorCategory::kParse, at(f[i].column),
                      names ? fmt::format("expected numbers, found a line of names ('{}'); a "
                                          "header may only be the first line",
                                          f[i].text)
                            : fmt::format("expected a number or NaN, found '{}'", f[i].text));
      }
      if (std::isinf(v) || (consequent && std::isnan(v))) {
        throw Error(ErrorCategory::kNumeric, at(f[i].column),
                    consequent
                        ? fmt::format("expected a finite consequent, found '{}'", f[i].text)
                        : fmt::format("expected a finite number or NaN, found '{}'", f[i].text));
      }
      t.values.push_back(v);
    }
    t.lines.push_back(line_no);
    if (end == text.size()) break;
  }
  return t;
}

}  // namespace

RuleTable parse_rule_table(std::string_view text, std::string_view file,
                           std::size_t expected_columns) {
  return parse_table(text, file, expected_columns, true);
}

RuleTable parse_observation_table(std::string_view text, std::string_view file,
                                  std::size_t expected_columns) {
  return parse_table(text, file, expected_columns, false);
}

RuleTable load_observation_table(const std::filesystem::path& file, std::size_t expected_columns) {
  return parse_observation_table(detail::read_input(file), file.string(), expected_columns);
}

RuleTable load_rule_table(const std::filesystem::path& file, std::size_t expected_columns) {
  return parse_rule_table(detail::read_input(file), file.string(), expected_columns);
}

std::string to_csv(const RuleTable& t) {
  std::string out;
  for (std::size_t i = 0; i < t.names.size(); ++i)
    out += (i ? "," : "") + t.names[i];
  if (!t.names.empty()) out += "\n";
  for (std::size_t r = 0; r < t.rows(); ++r) {
    for (std::size_t c = 0; c < t.columns; ++c) {
      const double v = t.at(r, c);
      out += (c ? "," : "") + (std::isnan(v) ? std::string("NaN") : fmt::format("{}", v));
    }
    out += "\n";
  }
  return out;
}

RuleTable to_rule_table(const RuleBase& rb, std::vector<std::string> names) {
  RuleTable t;
  t.names = std::move(names);
  t.columns = rb.dims() + 1;
  for (std::size_t k = 0; k < rb.size(); ++k) {
    const auto a = rb.antecedents(k);
    t.values.insert(t.values.end(), a.begin(), a.end());
    t.values.push_back(rb.consequent(k));
  }
  return t;
}

SourceLocation RuleTable::where(std::size_t row) const {
  return {file, row < lines.size() ? lines[row] : 0, 0};
}

void add_rules(RuleBase& rb, const RuleTable& t) {
  if (t.rows() > 0 && t.columns != rb.dims() + 1) {
    throw Error(
        ErrorCategory::kValidation, SourceLocation{t.file, 0, 0},
        fmt::format("rule table has {} columns, the rule base needs {}", t.columns, rb.dims() + 1));
  }
  for (std::size_t r = 0; r < t.rows(); ++r) {
    try {
      rb.add_rule(std::span<const double>(t.values.data() + r * t.columns, t.columns - 1),
                  t.at(r, t.columns - 1));
    } catch (const Error& e) {
      if (e.where()) throw;
      throw Error(e.category(), t.where(r), e.detail());
    }
  }
}

}  // namespace ethoarena::five
