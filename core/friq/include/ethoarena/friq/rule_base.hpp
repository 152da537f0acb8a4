#pragma once
/// @file
/// A FRIQ rule base: rows of crisp antecedent positions (states, then the action) and a singleton
/// consequent q. Rule order matters (reference updates and reduction follow it), so it is kept.
/// Text form: core/five's rule-table format (five/rule_table.hpp, one parser for both), columns =
/// antecedents then q. Parse errors name file, line and column.

#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace ethoarena::friq {

struct Problem;

class RuleBase {
 public:
  explicit RuleBase(std::size_t antecedents = 0) : antecedents_(antecedents) {}

  [[nodiscard]] std::size_t antecedent_count() const noexcept { return antecedents_; }
  [[nodiscard]] std::size_t size() const noexcept {
    return antecedents_ == 0 ? 0 : data_.size() / (antecedents_ + 1);
  }
  [[nodiscard]] bool empty() const noexcept { return size() == 0; }

  [[nodiscard]] std::span<const double> antecedents(std::size_t k) const {
    return {data_.data() + k * (antecedents_ + 1), antecedents_};
  }
  [[nodiscard]] double q(std::size_t k) const {
    return data_[k * (antecedents_ + 1) + antecedents_];
  }
  void set_q(std::size_t k, double q) { data_[k * (antecedents_ + 1) + antecedents_] = q; }

  /// Appends a rule; throws ethoarena::Error (kValidation) on a dimension mismatch.
  void append(std::span<const double> antecedents, double q);
  void insert(std::size_t k, std::span<const double> antecedents, double q);
  void erase(std::size_t k);
  /// Index of the first rule with exactly these antecedents, or size() when there is none.
  [[nodiscard]] std::size_t find(std::span<const double> antecedents) const;

  [[nodiscard]] bool operator==(const RuleBase&) const = default;

 private:
  std::size_t antecedents_;
  std::vector<double> data_;
};

/// Parses the text form. `antecedents` = expected antecedent count (0: take it from the first
/// row). Throws ethoarena::Error (kParse/kNumeric with file:line:col, kValidation for a column
/// count other than antecedents + 1).
[[nodiscard]] RuleBase parse_rule_base(std::string_view text, std::size_t antecedents,
                                       const std::string& file_name = "<rule base>");
/// Reads and parses a rule-base file (kIo when it cannot be read, e.g. a directory).
[[nodiscard]] RuleBase load_rule_base(const std::string& path, std::size_t antecedents);
/// The same for `problem`: its antecedent count, and every antecedent NaN or inside its
/// dimension's universe (kNumeric at the rule's file:line otherwise).
[[nodiscard]] RuleBase parse_rule_base(std::string_view text, const Problem& problem,
                                       const std::string& file_name = "<rule base>");
[[nodiscard]] RuleBase load_rule_base(const std::string& path, const Problem& problem);

/// CSV with a first comment line `# environment: ID` (the problem's registry id; readers skip
/// comments), a header of column names (`s1,s2,…,q`), full precision (%.17g): parses back exactly.
[[nodiscard]] std::string format_rule_base_csv(const RuleBase& rules, const Problem& problem);
/// The environment id a rule-base file records (`# environment: ID` among its leading comment
/// lines), or empty when it records none (e.g. the reference's text files).
[[nodiscard]] std::optional<std::string> rule_base_environment(std::string_view text);
/// The same for a file (kIo if it cannot be read).
[[nodiscard]] std::optional<std::string> rule_base_environment_of(const std::string& path);
/// Space-separated, 18 decimals, like the reference's golden file.
[[nodiscard]] std::string format_rule_base_text(const RuleBase& rules);
/// Human-readable table with linguistic labels, as dissertation Tables 1-5:
/// `R#  s1 s2 s3 s4 a  q` with q to 2 decimals.
[[nodiscard]] std::string format_rule_base_human(const RuleBase& rules, const Problem& problem);
/// The linguistic label of value `v` in dimension `d` (the grid value within 1e-6), or the number.
[[nodiscard]] std::string label_of(const Problem& problem, std::size_t d, double v);

}  // namespace ethoarena::friq
