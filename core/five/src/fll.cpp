#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>
#include <string>

#include "ethoarena/common/error.hpp"
#include "ethoarena/common/staged_output.hpp"
#include "ethoarena/five/linguistic.hpp"
#include "fmt/format.h"
#include "read_input.hpp"

namespace ethoarena::five {

// ---------------------------------------------------------------------------------------------
// Model

double Term::core() const {
  switch (shape) {
    case Shape::kTriangle:
      return params.at(1);
    case Shape::kTrapezoid:
      return (params.at(1) + params.at(2)) / 2;
    case Shape::kConstant:
      return params.at(0);
  }
  return params.at(0);
}

std::optional<std::size_t> Variable::term_index(std::string_view term) const {
  for (std::size_t i = 0; i < terms.size(); ++i) {
    if (terms[i].name == term) return i;
  }
  return std::nullopt;
}

Universe Variable::universe() const {
  if (colon) return Universe::colon((*colon)[0], (*colon)[1], (*colon)[2]);
  if (points) return Universe::linspace(min, max, *points);
  return Universe::linspace(min, max, 1001);
}

bool Variable::singleton() const {
  return !terms.empty() && std::all_of(terms.begin(), terms.end(), [](const Term& t) {
    return t.shape == Term::Shape::kConstant;
  });
}

VagueEnvironment Variable::vague_environment() const {
  Universe u = universe();
  if (scaling) return VagueEnvironment::constant(std::move(u), *scaling);
  std::vector<ScalingPoint> psc;
  for (const auto& t : terms) {
    switch (t.shape) {
      case Term::Shape::kTriangle:
        psc.push_back(from_trimf(t.params[0], t.params[1], t.params[2]));
        break;
      case Term::Shape::kTrapezoid: {
        const auto two = from_trapmf(t.params[0], t.params[1], t.params[2], t.params[3]);
        psc.insert(psc.end(), two.begin(), two.end());
        break;
      }
      case Term::Shape::kConstant:
        throw Error(ErrorCategory::kValidation,
                    fmt::format("variable '{}': Constant term '{}' has no scaling (mixing Constant "
                                "and shaped terms is not supported; use '#five: scaling')",
                                name, t.name));
    }
  }
  if (psc.empty()) {
    throw Error(ErrorCategory::kValidation, fmt::format("variable '{}' has no terms", name));
  }
  return VagueEnvironment::from_points(std::move(u), psc, nls);
}

std::optional<std::size_t> LinguisticRuleBase::input_index(std::string_view n) const {
  for (std::size_t i = 0; i < inputs.size(); ++i) {
    if (inputs[i].name == n) return i;
  }
  return std::nullopt;
}

std::optional<std::size_t> LinguisticRuleBase::output_index(std::string_view n) const {
  for (std::size_t i = 0; i < outputs.size(); ++i) {
    if (outputs[i].name == n) return i;
  }
  return std::nullopt;
}

RuleBase LinguisticRuleBase::to_rule_base(std::size_t output) const {
  if (output >= outputs.size()) {
    throw Error(ErrorCategory::kValidation,
                fmt::format("rule base '{}' has no output {}", name, output));
  }
  if (inputs.empty()) {
    throw Error(ErrorCategory::kValidation, fmt::format("rule base '{}' has no inputs", name));
  }
  const Variable& out = outputs[output];
  std::vector<VagueEnvironment> ves;
  for (const auto& v : inputs)
    ves.push_back(v.vague_environment());
  std::optional<VagueEnvironment> cve;
  if (!out.singleton()) cve = out.vague_environment();
  RuleBase rb(std::move(ves), std::move(cve));
  if (lambda) rb.set_lambda(*lambda);
  std::vector<double> a(inputs.size());
  for (const auto& r : rules) {
    if (output >= r.consequents.size() || !r.consequents[output]) continue;
    for (std::size_t i = 0; i < inputs.size(); ++i) {
      a[i] = r.antecedents[i] ? inputs[i].terms[*r.antecedents[i]].core()
                              : std::numeric_limits<double>::quiet_NaN();
    }
    try {
      rb.add_rule(a, out.terms[*r.consequents[output]].core());
    } catch (const Error& e) {
      throw Error(e.category(), r.where, e.detail());
    }
  }
  return rb;
}

std::string LinguisticRuleBase::ignored_settings_warning() const {
  if (ignored_settings.empty()) return {};
  std::string file = ignored_settings.front().where.file;
  std::string out = fmt::format(
      "{}: FIVE does not use these fuzzylite settings (fuzzylite computes a different result "
      "from this file): ",
      file);
  constexpr std::size_t kShown = 12;
  for (std::size_t i = 0; i < ignored_settings.size() && i < kShown; ++i) {
    const auto& g = ignored_settings[i];
    out += fmt::format("{}{} {} ({}line {})", i ? ", " : "", g.key, g.value,
                       g.owner.empty() ? "" : g.owner + ", ", g.where.line);
  }
  if (ignored_settings.size() > kShown)
    out += fmt::format(" and {} more", ignored_settings.size() - kShown);
  return out;
}

Reasoner LinguisticRuleBase::compile(std::size_t output, ReasonerOptions options) const {
  return Reasoner(to_rule_base(output), options);
}

// ---------------------------------------------------------------------------------------------
// Parser

namespace {

struct Token {
  std::string_view text;
  int column = 0;  // 1-based
};

class Parser {
 public:
  Parser(std::string_view text, std::string_view file) : text_(text), file_(file) {}

  LinguisticRuleBase run() {
    std::size_t pos = 0;
    while (pos <= text_.size()) {
      const std::size_t end = std::min(text_.find('\n', pos), text_.size());
      std::string_view line = text_.substr(pos, end - pos);
      if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
      ++line_no_;
      this->line(line);
      if (end == text_.size()) break;
      pos = end + 1;
    }
    if (!seen_engine_ && rb_.inputs.empty() && rb_.outputs.empty()) {
      fail(1, "expected 'Engine:', 'InputVariable:' or 'OutputVariable:' (empty rule base)");
    }
    return std::move(rb_);
  }

 private:
  enum class Section { kNone, kEngine, kInput, kOutput, kRules };

  [[noreturn]] void fail(int column, const std::string& what) const {
    throw Error(ErrorCategory::kParse, SourceLocation{std::string(file_), line_no_, column}, what);
  }

  // Every ASCII blank separates tokens: a stray carriage return inside a line must not become part
  // of a name, or writing the name back at a line end would lose it (found by the fuzzer).
  static bool blank(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f'; }

  static std::vector<Token> split(std::string_view s, int base_column) {
    std::vector<Token> out;
    std::size_t i = 0;
    while (i < s.size()) {
      while (i < s.size() && blank(s[i]))
        ++i;
      const std::size_t b = i;
      while (i < s.size() && !blank(s[i]))
        ++i;
      if (i > b) out.push_back({s.substr(b, i - b), base_column + int(b)});
    }
    return out;
  }

  double number(const Token& t) const {
    double v = 0;
    std::string_view s = t.text;
    if (!s.empty() && s.front() == '+') s.remove_prefix(1);
    const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
    if (r.ec != std::errc() || r.ptr != s.data() + s.size()) {
      fail(t.column, fmt::format("expected a number, found '{}'", t.text));
    }
    return v;
  }

  Variable& current_variable(int column) {
    if (section_ == Section::kInput) return rb_.inputs.back();
    if (section_ == Section::kOutput) return rb_.outputs.back();
    fail(column, "this setting belongs to an InputVariable or OutputVariable");
  }

  void directive(std::string_view body, int column) {
    const auto tok = split(body, column);
    if (tok.empty()) fail(column, "expected a FIVE setting after '#five:'");
    const std::string_view key = tok[0].text;
    auto need = [&](std::size_t n) {
      if (tok.size() != n + 1) {
        fail(tok[0].column, fmt::format("'#five: {}' expects {} value(s)", key, n));
      }
    };
    if (key == "lambda") {
      need(1);
      const double l = number(tok[1]);
      if (!(l > 0) || !std::isfinite(l)) fail(tok[1].column, "expected lambda > 0");
      rb_.lambda = l;
    } else if (key == "universe") {
      need(3);
      const double a = number(tok[1]);
      const double d = number(tok[2]);
      const double b = number(tok[3]);
      if (!std::isfinite(a) || !std::isfinite(b) || !(a < b)) {
        fail(tok[1].column, "expected a finite universe with first < last");
      }
      if (!(d > 0) || !std::isfinite(d) || (b - a) / d > 1e7) {
        fail(tok[2].column, "expected a step > 0 giving at most 1e7 points");
      }
      current_variable(tok[0].column).colon = std::vector<double>{a, d, b};
    } else if (key == "points") {
      need(1);
      const double n = number(tok[1]);
      if (!(n >= 2 && n <= 1e7 && n == std::floor(n))) fail(tok[1].column, "expected points >= 2");
      current_variable(tok[0].column).points = static_cast<std::size_t>(n);
    } else if (key == "nls") {
      need(1);
      const double c = number(tok[1]);
      if (!(c > 0)) fail(tok[1].column, "expected nls > 0");
      current_variable(tok[0].column).nls = c;
    } else if (key == "scaling") {
      need(1);
      const double s = number(tok[1]);
      if (!(s >= 0) || std::isinf(s)) fail(tok[1].column, "expected a finite scaling >= 0");
      current_variable(tok[0].column).scaling = s;
    } else {
      fail(tok[0].column, fmt::format("unknown FIVE setting '{}' (expected lambda, universe, "
                                      "points, nls or scaling)",
                                      key));
    }
  }

  void line(std::string_view raw) {
    std::string_view s = raw;
    const std::size_t hash = s.find('#');
    if (hash != std::string_view::npos) {
      std::string_view comment = s.substr(hash + 1);
      constexpr std::string_view kFive = "five:";
      const std::size_t lead = comment.find_first_not_of(" \t");
      if (lead != std::string_view::npos && comment.substr(lead, kFive.size()) == kFive) {
        const std::size_t body = hash + 1 + lead + kFive.size();
        directive(raw.substr(body), int(body) + 1);
      }
      s = s.substr(0, hash);
    }
    const std::size_t first = s.find_first_not_of(" \t");
    if (first == std::string_view::npos) return;
    const std::size_t colon = s.find(':', first);
    if (colon == std::string_view::npos) {
      fail(int(first) + 1, "expected 'key: value'");
    }
    const std::string_view key = s.substr(first, colon - first);
    const std::string_view value = s.substr(colon + 1);
    const int vcol = int(colon) + 2;
    const auto tok = split(value, vcol);
    const int kcol = int(first) + 1;

    if (key == "Engine") {
      section_ = Section::kEngine;
      seen_engine_ = true;
      rb_.name = tok.empty() ? "" : std::string(tok[0].text);
      return;
    }
    if (key == "InputVariable" || key == "OutputVariable") {
      if (tok.size() != 1) fail(vcol, fmt::format("expected one name after '{}:'", key));
      const std::string name(tok[0].text);
      if (rb_.input_index(name) || rb_.output_index(name)) {
        fail(tok[0].column, fmt::format("variable '{}' is defined twice", name));
      }
      if (!rb_.rules.empty()) {
        fail(kcol, "variables must be defined before the rules that use them");
      }
      Variable v;
      v.name = name;
      if (key == "InputVariable") {
        section_ = Section::kInput;
        rb_.inputs.push_back(std::move(v));
      } else {
        section_ = Section::kOutput;
        rb_.outputs.push_back(std::move(v));
      }
      return;
    }
    if (key == "RuleBlock") {
      section_ = Section::kRules;
      return;
    }
    if (key == "description") return;
    if (key == "enabled") {
      if (value_text(tok) != "true") ignored(key, tok, kcol);
      return;
    }
    switch (section_) {
      case Section::kNone:
        fail(kcol, fmt::format("expected 'Engine:', 'InputVariable:', 'OutputVariable:' or "
                               "'RuleBlock:', found '{}:'",
                               key));
      case Section::kEngine:
        fail(kcol, fmt::format("unexpected '{}:' in Engine (expected 'description:' or a "
                               "variable)",
                               key));
      case Section::kInput:
      case Section::kOutput:
        variable_key(key, tok, kcol, vcol);
        return;
      case Section::kRules:
        rule_key(key, value, tok, kcol, vcol);
        return;
    }
  }

  void variable_key(std::string_view key, const std::vector<Token>& tok, int kcol, int vcol) {
    Variable& v = current_variable(kcol);
    if (key == "range") {
      if (tok.size() != 2) fail(vcol, "expected 'range: min max'");
      v.min = number(tok[0]);
      v.max = number(tok[1]);
      if (!(v.min < v.max) || !std::isfinite(v.min) || !std::isfinite(v.max)) {
        fail(tok[0].column, "expected a finite range with min < max");
      }
      return;
    }
    if (key == "term") {
      if (tok.size() < 2) fail(vcol, "expected 'term: NAME Triangle|Trapezoid|Constant values'");
      Term t;
      t.name = std::string(tok[0].text);
      if (v.term_index(t.name))
        fail(tok[0].column, fmt::format("term '{}' is defined twice", t.name));
      std::size_t want = 0;
      if (tok[1].text == "Triangle") {
        t.shape = Term::Shape::kTriangle;
        want = 3;
      } else if (tok[1].text == "Trapezoid") {
        t.shape = Term::Shape::kTrapezoid;
        want = 4;
      } else if (tok[1].text == "Constant") {
        t.shape = Term::Shape::kConstant;
        want = 1;
      } else {
        fail(tok[1].column, fmt::format("unsupported term type '{}' (expected Triangle, "
                                        "Trapezoid or Constant)",
                                        tok[1].text));
      }
      // fuzzylite may append a height; accept and ignore one extra value for shaped terms.
      if (tok.size() - 2 != want && !(want > 1 && tok.size() - 2 == want + 1)) {
        fail(tok[1].column, fmt::format("{} expects {} values", tok[1].text, want));
      }
      for (std::size_t i = 0; i < want; ++i) {
        const double x = number(tok[2 + i]);
        if (!std::isfinite(x)) fail(tok[2 + i].column, "expected a finite number");
        t.params.push_back(x);
      }
      if (!std::is_sorted(t.params.begin(), t.params.end())) {
        fail(tok[2].column, fmt::format("{} values must be non-decreasing", tok[1].text));
      }
      v.terms.push_back(std::move(t));
      return;
    }
    static constexpr std::string_view kIgnored[] = {"lock-range", "aggregation",   "defuzzifier",
                                                    "default",    "lock-previous", "lock-valid"};
    if (std::find(std::begin(kIgnored), std::end(kIgnored), key) != std::end(kIgnored)) {
      const std::string value = value_text(tok);
      // Settings whose value changes nothing in fuzzylite either are not worth a warning.
      const bool neutral =
          value == "none" || value == "false" || (key == "default" && value == "nan");
      if (!neutral) ignored(key, tok, kcol);
      return;
    }
    fail(kcol, fmt::format("unknown variable setting '{}' (expected range, term, enabled, "
                           "description, lock-range, aggregation, defuzzifier, default or "
                           "lock-previous)",
                           key));
  }

  void rule_key(std::string_view key, std::string_view, const std::vector<Token>& tok, int kcol,
                int vcol) {
    static constexpr std::string_view kIgnored[] = {"conjunction", "disjunction", "implication",
                                                    "activation"};
    if (std::find(std::begin(kIgnored), std::end(kIgnored), key) != std::end(kIgnored)) {
      if (value_text(tok) != "none") ignored(key, tok, kcol);
      return;
    }
    if (key != "rule") {
      fail(kcol, fmt::format("unknown RuleBlock setting '{}' (expected rule, conjunction, "
                             "disjunction, implication or activation)",
                             key));
    }
    LinguisticRule r;
    r.where = SourceLocation{std::string(file_), line_no_, kcol};
    r.antecedents.assign(rb_.inputs.size(), std::nullopt);
    r.consequents.assign(rb_.outputs.size(), std::nullopt);
    std::size_t i = 0;
    auto expect = [&](std::string_view word) {
      if (i >= tok.size())
        fail(tok.empty() ? vcol : tok.back().column,
             fmt::format("expected '{}' at end of rule", word));
      if (tok[i].text != word) {
        fail(tok[i].column, fmt::format("expected '{}', found '{}'", word, tok[i].text));
      }
      ++i;
    };
    auto word = [&](std::string_view what) -> const Token& {
      if (i >= tok.size()) {
        fail(tok.empty() ? vcol : tok.back().column + int(tok.back().text.size()),
             fmt::format("expected {} at end of rule", what));
      }
      return tok[i++];
    };
    std::vector<bool> mentioned(rb_.inputs.size(), false);
    expect("if");
    bool any_antecedent = false;
    while (true) {
      const Token& var = word("an input variable");
      const auto vi = rb_.input_index(var.text);
      if (!vi) fail(var.column, fmt::format("unknown input variable '{}'", var.text));
      expect("is");
      const Token& term = word("a term");
      if (term.text == "not" || term.text == "very" || term.text == "somewhat" ||
          term.text == "seldom" || term.text == "extremely") {
        fail(term.column,
             fmt::format("hedge '{}' is not supported by FIVE (expected a term)", term.text));
      }
      if (mentioned[*vi]) {
        fail(var.column, fmt::format("input '{}' appears twice in the rule", var.text));
      }
      mentioned[*vi] = true;
      if (term.text != "any") {
        const auto ti = rb_.inputs[*vi].term_index(term.text);
        if (!ti) {
          fail(term.column, fmt::format("unknown term '{}' of input '{}'", term.text, var.text));
        }
        r.antecedents[*vi] = *ti;
      }
      any_antecedent = true;
      const Token& next = word("'and' or 'then'");
      if (next.text == "then") break;
      if (next.text == "or") fail(next.column, "'or' is not supported by FIVE (expected 'and')");
      if (next.text != "and") {
        fail(next.column, fmt::format("expected 'and' or 'then', found '{}'", next.text));
      }
    }
    (void)any_antecedent;
    bool any_consequent = false;
    while (true) {
      const Token& var = word("an output variable");
      const auto oi = rb_.output_index(var.text);
      if (!oi) fail(var.column, fmt::format("unknown output variable '{}'", var.text));
      expect("is");
      const Token& term = word("a term");
      const auto ti = rb_.outputs[*oi].term_index(term.text);
      if (!ti)
        fail(term.column, fmt::format("unknown term '{}' of output '{}'", term.text, var.text));
      if (r.consequents[*oi]) fail(var.column, fmt::format("output '{}' appears twice", var.text));
      r.consequents[*oi] = *ti;
      any_consequent = true;
      if (i == tok.size()) break;
      const Token& next = word("'and'");
      if (next.text == "with") fail(next.column, "rule weights ('with') are not supported by FIVE");
      if (next.text != "and")
        fail(next.column, fmt::format("expected 'and', found '{}'", next.text));
    }
    if (!any_consequent) fail(vcol, "expected a consequent");
    rb_.rules.push_back(std::move(r));
  }

  // The value tokens of a `key: value` line joined by one space.
  static std::string value_text(const std::vector<Token>& tok) {
    std::string v;
    for (std::size_t i = 0; i < tok.size(); ++i)
      v += (i > 0 ? " " : "") + std::string(tok[i].text);
    return v;
  }

  void ignored(std::string_view key, const std::vector<Token>& tok, int kcol) {
    if (rb_.ignored_settings.size() >= 1000) return;  // bounded: a warning, not a record
    std::string where;
    if (section_ == Section::kInput || section_ == Section::kOutput) {
      where = (section_ == Section::kInput ? rb_.inputs : rb_.outputs).back().name;
    } else if (section_ == Section::kRules) {
      where = "RuleBlock";
    }
    rb_.ignored_settings.push_back({std::string(key), value_text(tok).substr(0, 200), where,
                                    SourceLocation{std::string(file_), line_no_, kcol}});
  }

  std::string_view text_;
  std::string_view file_;
  int line_no_ = 0;
  Section section_ = Section::kNone;
  bool seen_engine_ = false;
  LinguisticRuleBase rb_;
};

std::string num(double v) {
  return fmt::format("{}", v);
}

}  // namespace

LinguisticRuleBase parse_fll(std::string_view text, std::string_view file) {
  return Parser(text, file).run();
}

LinguisticRuleBase load_fll(const std::filesystem::path& file) {
  const std::string text = detail::read_input(file);
  return parse_fll(text, file.string());
}

std::string to_fll(const LinguisticRuleBase& rb) {
  std::string out = fmt::format("Engine: {}\n", rb.name);
  if (rb.lambda) out += fmt::format("#five: lambda {}\n", num(*rb.lambda));
  auto variable = [&](const Variable& v, bool input) {
    out += fmt::format("{}: {}\n", input ? "InputVariable" : "OutputVariable", v.name);
    out += "  enabled: true\n";
    out += fmt::format("  range: {} {}\n", num(v.min), num(v.max));
    out += "  lock-range: false\n";
    if (v.colon) {
      out += fmt::format("  #five: universe {} {} {}\n", num((*v.colon)[0]), num((*v.colon)[1]),
                         num((*v.colon)[2]));
    }
    if (v.points) out += fmt::format("  #five: points {}\n", *v.points);
    if (v.nls) out += fmt::format("  #five: nls {}\n", num(*v.nls));
    if (v.scaling) out += fmt::format("  #five: scaling {}\n", num(*v.scaling));
    if (!input) {
      if (v.singleton()) {
        out += "  aggregation: none\n  defuzzifier: WeightedAverage Automatic\n";
      } else {
        out += "  aggregation: Maximum\n  defuzzifier: Centroid 200\n";
      }
      out += "  default: nan\n  lock-previous: false\n";
    }
    for (const auto& t : v.terms) {
      const char* shape = t.shape == Term::Shape::kTriangle    ? "Triangle"
                          : t.shape == Term::Shape::kTrapezoid ? "Trapezoid"
                                                               : "Constant";
      out += fmt::format("  term: {} {}", t.name, shape);
      for (const double p : t.params)
        out += " " + num(p);
      out += "\n";
    }
  };
  for (const auto& v : rb.inputs)
    variable(v, true);
  for (const auto& v : rb.outputs)
    variable(v, false);
  out +=
      "RuleBlock: five\n  enabled: true\n  conjunction: AlgebraicProduct\n"
      "  disjunction: none\n  implication: AlgebraicProduct\n  activation: General\n";
  for (const auto& r : rb.rules) {
    std::string ante;
    for (std::size_t i = 0; i < rb.inputs.size(); ++i) {
      if (!r.antecedents[i]) continue;
      ante += fmt::format("{}{} is {}", ante.empty() ? "" : " and ", rb.inputs[i].name,
                          rb.inputs[i].terms[*r.antecedents[i]].name);
    }
    if (ante.empty() && !rb.inputs.empty()) ante = rb.inputs[0].name + " is any";
    std::string cons;
    for (std::size_t o = 0; o < rb.outputs.size(); ++o) {
      if (!r.consequents[o]) continue;
      cons += fmt::format("{}{} is {}", cons.empty() ? "" : " and ", rb.outputs[o].name,
                          rb.outputs[o].terms[*r.consequents[o]].name);
    }
    out += fmt::format("  rule: if {} then {}\n", ante, cons);
  }
  return out;
}

}  // namespace ethoarena::five
