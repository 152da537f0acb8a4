#pragma once
/// @file
/// Linguistic rule bases in FLL (the FuzzyLite Language), readable by fuzzylite's own tools, and
/// their compilation into FIVE rule bases.
///
/// Supported FLL subset: `Engine:`, `InputVariable:` / `OutputVariable:` with `range:` and
/// `term: NAME Triangle a b c | Trapezoid a b c d | Constant v` (other keys such as `enabled:`,
/// `description:`, `defuzzifier:` are accepted and kept out of FIVE), `RuleBlock:` with
/// `rule: if X is T [and Y is U ...] then Z is C [and W is D ...]`. `X is any` or a missing input
/// means "don't care". FIVE settings live in comments fuzzylite ignores:
///   `#five: lambda 5`            (engine level; Shepard exponent)
///   `#five: universe -8 0.016 8` (per variable; MATLAB first:step:last, default 1001 points on
///                                  the range)
///   `#five: points 501`          (per variable; linspace over the range)
///   `#five: nls 2`               (per variable; non-linear scaling mode)
///   `#five: scaling 10`          (per variable; constant scaling instead of the terms' slopes)
/// Term cores: Triangle b; Trapezoid (b+c)/2; Constant v (singleton consequent). Outputs with
/// only Constant terms get singleton consequents, others a consequent VE from their terms.
/// Parse errors throw ethoarena::Error (kParse) with file, line, column and what was expected.

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "ethoarena/common/error.hpp"
#include "ethoarena/five/reasoner.hpp"
#include "ethoarena/five/rule_base.hpp"

namespace ethoarena::five {

struct Term {
  enum class Shape { kTriangle, kTrapezoid, kConstant };
  std::string name;
  Shape shape = Shape::kTriangle;
  std::vector<double> params;  ///< 3, 4 or 1 values
  /// The crisp core position FIVE uses for this term.
  [[nodiscard]] double core() const;
  friend bool operator==(const Term&, const Term&) = default;
};

struct Variable {
  std::string name;
  double min = 0;
  double max = 1;
  std::vector<Term> terms;
  std::optional<std::vector<double>> colon;  ///< `#five: universe first step last`
  std::optional<std::size_t> points;         ///< `#five: points n`
  std::optional<double> nls;                 ///< `#five: nls c`
  std::optional<double> scaling;             ///< `#five: scaling s`
  [[nodiscard]] std::optional<std::size_t> term_index(std::string_view term) const;
  /// The universe (colon, points or 1001 points on [min, max]).
  [[nodiscard]] Universe universe() const;
  /// The vague environment from the terms' slopes (or the constant scaling).
  [[nodiscard]] VagueEnvironment vague_environment() const;
  /// True when every term is a Constant (singleton consequents).
  [[nodiscard]] bool singleton() const;
  friend bool operator==(const Variable&, const Variable&) = default;
};

struct LinguisticRule {
  /// Per input variable: term index, or empty = don't care.
  std::vector<std::optional<std::size_t>> antecedents;
  /// Per output variable: term index, or empty = this rule says nothing about that output.
  std::vector<std::optional<std::size_t>> consequents;
  SourceLocation where;  ///< where it was read (not compared)
  friend bool operator==(const LinguisticRule& a, const LinguisticRule& b) {
    return a.antecedents == b.antecedents && a.consequents == b.consequents;
  }
};

/// An FLL setting that fuzzylite uses and FIVE does not (implication, aggregation, activation,
/// defuzzifier, conjunction, disjunction, default, lock-*, `enabled: false`): fuzzylite and FIVE
/// compute different things from such a file. Values that change nothing (`none`, `false`,
/// `default: nan`, `enabled: true`) are not recorded.
struct IgnoredSetting {
  std::string key;    ///< e.g. "implication"
  std::string value;  ///< e.g. "AlgebraicProduct"
  std::string owner;  ///< the variable's name, "RuleBlock", or empty (engine level)
  SourceLocation where;
};

class LinguisticRuleBase {
 public:
  std::string name;
  std::vector<Variable> inputs;
  std::vector<Variable> outputs;
  std::vector<LinguisticRule> rules;
  std::optional<double> lambda;
  /// Settings read but not used by FIVE, in file order (not compared by ==).
  std::vector<IgnoredSetting> ignored_settings;

  [[nodiscard]] std::optional<std::size_t> input_index(std::string_view name) const;
  [[nodiscard]] std::optional<std::size_t> output_index(std::string_view name) const;
  /// The FIVE rule base for one output: the rules that name it, antecedents = term cores (NaN =
  /// don't care), consequent = core of its term.
  [[nodiscard]] RuleBase to_rule_base(std::size_t output = 0) const;
  /// to_rule_base() wrapped in the optimised reasoner.
  [[nodiscard]] Reasoner compile(std::size_t output = 0, ReasonerOptions options = {}) const;
  /// One line naming every ignored setting ("FIVE ignores these fuzzylite settings: …"), or
  /// empty when there are none.
  [[nodiscard]] std::string ignored_settings_warning() const;
  friend bool operator==(const LinguisticRuleBase& a, const LinguisticRuleBase& b) {
    return a.name == b.name && a.inputs == b.inputs && a.outputs == b.outputs &&
           a.rules == b.rules && a.lambda == b.lambda;
  }
};

/// Parses FLL text; `file` names the source in error messages.
[[nodiscard]] LinguisticRuleBase parse_fll(std::string_view text, std::string_view file = "<fll>");
/// Reads and parses an FLL file (kIo if it cannot be read).
[[nodiscard]] LinguisticRuleBase load_fll(const std::filesystem::path& file);
/// Writes FLL that fuzzylite can open and that parse_fll reads back equal (FIVE settings as
/// `#five:` comments; Takagi-Sugeno/Mamdani operators chosen so fuzzylite can evaluate it).
[[nodiscard]] std::string to_fll(const LinguisticRuleBase& rb);

}  // namespace ethoarena::five
