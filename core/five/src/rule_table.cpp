#include "ethoarena/five/rule_table.hpp"

#include <charconv>
#include <cmath>
#include <limits>

#include "ethoarena/common/error.hpp"
#include "ethoarena/common/staged_output.hpp"
#include "fmt/format.h"

namespace ethoarena::five {

namespace {

struct Field {
  std::string_view text;
  int column;
};

std::vector<Field> fields(std::string_view line, bool comma) {
  std::vector<Field> out;
  std::size_t i = 0;
  if (comma) {
    while (true) {
      const std::size_t e = std::min(line.find(',', i), line.size());
      std::string_view f = line.substr(i, e - i);
      std::size_t lead = 0;
      while (lead < f.size() && (f[lead] == ' ' || f[lead] == '\t'))
        ++lead;
      f.remove_prefix(lead);
      while (!f.empty() && (f.back() == ' ' || f.back() == '\t'))
        f.remove_suffix(1);
      out.push_back({f, int(i + lead) + 1});
      if (e == line.size()) break;
      i = e + 1;
    }
    return out;
  }
  while (i < line.size()) {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t'))
      ++i;
    const std::size_t b = i;
    while (i < line.size() && line[i] != ' ' && line[i] != '\t')
      ++i;
    if (i > b) out.push_back({line.substr(b, i - b), int(b) + 1});
  }
  return out;
}

bool parse_number(std::string_view s, double& v) {
  if (s.empty()) {
    v = std::numeric_limits<double>::quiet_NaN();
    return true;
  }
  if (s.front() == '+') s.remove_prefix(1);
  if (s == "NaN" || s == "nan" || s == "NAN") {
    v = std::numeric_limits<double>::quiet_NaN();
    return true;
  }
  const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
  return r.ec == std::errc() && r.ptr == s.data() + s.size();
}

}  // namespace

RuleTable parse_rule_table(std::string_view text, std::string_view file) {
  RuleTable t;
  int line_no = 0;
  std::size_t pos = 0;
  bool first_data = true;
  while (pos <= text.size()) {
    const std::size_t end = std::min(text.find('\n', pos), text.size());
    std::string_view line = text.substr(pos, end - pos);
    ++line_no;
    pos = end + 1;
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    const std::size_t hash = line.find('#');
    if (hash != std::string_view::npos) line = line.substr(0, hash);
    if (line.find_first_not_of(" \t") == std::string_view::npos) {
      if (end == text.size()) break;
      continue;
    }
    const bool comma = line.find(',') != std::string_view::npos;
    const auto f = fields(line, comma);
    if (first_data) {
      first_data = false;
      double probe = 0;
      if (!parse_number(f[0].text, probe) || f[0].text.empty()) {
        // A header line of names.
        bool header = true;
        for (const auto& x : f)
          header = header && !x.text.empty();
        if (header) {
          for (const auto& x : f)
            t.names.emplace_back(x.text);
          t.columns = f.size();
          if (t.columns < 2) {
            throw Error(ErrorCategory::kParse, SourceLocation{std::string(file), line_no, 1},
                        "expected at least two columns (antecedents and a consequent)");
          }
          if (end == text.size()) break;
          continue;
        }
      }
    }
    if (t.columns == 0) t.columns = f.size();
    if (t.columns < 2) {
      throw Error(ErrorCategory::kParse, SourceLocation{std::string(file), line_no, 1},
                  "expected at least two columns (antecedents and a consequent)");
    }
    if (f.size() != t.columns) {
      throw Error(ErrorCategory::kParse,
                  SourceLocation{std::string(file), line_no, f.back().column},
                  fmt::format("expected {} values, found {}", t.columns, f.size()));
    }
    for (std::size_t i = 0; i < f.size(); ++i) {
      double v = 0;
      if (!parse_number(f[i].text, v) || std::isinf(v) || (i + 1 == f.size() && std::isnan(v))) {
        throw Error(ErrorCategory::kParse, SourceLocation{std::string(file), line_no, f[i].column},
                    i + 1 == f.size()
                        ? fmt::format("expected a finite consequent, found '{}'", f[i].text)
                        : fmt::format("expected a number or NaN, found '{}'", f[i].text));
      }
      t.values.push_back(v);
    }
    if (end == text.size()) break;
  }
  return t;
}

RuleTable load_rule_table(const std::filesystem::path& file) {
  return parse_rule_table(read_file(file), file.string());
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

void add_rules(RuleBase& rb, const RuleTable& t) {
  if (t.rows() > 0 && t.columns != rb.dims() + 1) {
    throw Error(
        ErrorCategory::kValidation,
        fmt::format("rule table has {} columns, the rule base needs {}", t.columns, rb.dims() + 1));
  }
  for (std::size_t r = 0; r < t.rows(); ++r) {
    rb.add_rule(std::span<const double>(t.values.data() + r * t.columns, t.columns - 1),
                t.at(r, t.columns - 1));
  }
}

}  // namespace ethoarena::five
