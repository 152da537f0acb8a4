#include "ethoarena/automaton/five_transition.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <sstream>
#include <vector>

#include "ethoarena/common/staged_output.hpp"
#include "ethoarena/five/linguistic.hpp"

namespace ethoarena::automaton {

class FiveTransition final : public TransitionFunction {
 public:
  FiveTransition(std::string source, std::vector<InputRef> inputs, std::vector<double> lo,
                 std::vector<double> hi, five::Reasoner reasoner, std::string output,
                 SourceLocation output_where)
      : source_(std::move(source)),
        inputs_(std::move(inputs)),
        lo_(std::move(lo)),
        hi_(std::move(hi)),
        reasoner_(std::move(reasoner)),
        output_(std::move(output)),
        output_where_(std::move(output_where)),
        x_(inputs_.size()) {}

  [[nodiscard]] const std::vector<InputRef>& inputs() const override { return inputs_; }
  [[nodiscard]] double evaluate(std::span<const double> x) const override {
    for (std::size_t i = 0; i < x.size(); ++i)
      x_[i] = std::clamp(x[i], lo_[i], hi_[i]);
    return reasoner_.conclude(x_);
  }
  [[nodiscard]] const std::string& source() const override { return source_; }
  [[nodiscard]] const std::string& output() const noexcept { return output_; }
  [[nodiscard]] const SourceLocation& output_where() const noexcept { return output_where_; }

 private:
  std::string source_;
  std::vector<InputRef> inputs_;
  std::vector<double> lo_, hi_;
  five::Reasoner reasoner_;
  std::string output_;
  SourceLocation output_where_;
  mutable std::vector<double> x_;  // scratch; one automaton per thread (see TransitionFunction)
};

namespace {

/// Line numbers of `InputVariable: NAME` / `OutputVariable: NAME` declarations (five's Variable
/// does not keep them).
std::vector<std::pair<std::string, int>> declarations(const std::string& text,
                                                      std::string_view key) {
  std::vector<std::pair<std::string, int>> out;
  std::istringstream in(text);
  int line_no = 0;
  for (std::string line; std::getline(in, line);) {
    ++line_no;
    const auto k = line.find(key);
    if (k == std::string::npos || line.find_first_not_of(" \t") != k) continue;
    std::istringstream rest(line.substr(k + key.size()));
    std::string name;
    if (rest >> name) out.emplace_back(name, line_no);
  }
  return out;
}

int line_of(const std::vector<std::pair<std::string, int>>& decl, const std::string& name) {
  for (const auto& [n, l] : decl) {
    if (n == name) return l;
  }
  return 0;
}

}  // namespace

std::shared_ptr<const TransitionFunction> load_five_transition(const std::filesystem::path& file) {
  const std::string text = read_file(file);
  const std::string source = file.string();
  five::LinguisticRuleBase rb = five::parse_fll(text, source);
  if (rb.outputs.size() != 1) {
    throw Error(ErrorCategory::kValidation, SourceLocation{source, 0, 0},
                fmt::format("a state rule base needs exactly one output variable, found {}",
                            rb.outputs.size()));
  }
  if (rb.rules.empty()) {
    throw Error(ErrorCategory::kValidation, SourceLocation{source, 0, 0}, "rule base has no rules");
  }
  const auto in_decl = declarations(text, "InputVariable:");
  const auto out_decl = declarations(text, "OutputVariable:");
  std::vector<InputRef> inputs;
  std::vector<double> lo, hi;
  for (const auto& v : rb.inputs) {
    inputs.push_back({v.name, SourceLocation{source, line_of(in_decl, v.name), 0}});
    const auto u = v.universe();
    lo.push_back(u.front());
    hi.push_back(u.back());
  }
  five::Reasoner reasoner = rb.compile(0);
  return std::make_shared<FiveTransition>(
      source, std::move(inputs), std::move(lo), std::move(hi), std::move(reasoner),
      rb.outputs[0].name, SourceLocation{source, line_of(out_decl, rb.outputs[0].name), 0});
}

std::string output_name(const TransitionFunction& f) {
  const auto* five = dynamic_cast<const FiveTransition*>(&f);
  return five ? five->output() : std::string{};
}

SourceLocation output_location(const TransitionFunction& f) {
  const auto* five = dynamic_cast<const FiveTransition*>(&f);
  return five ? five->output_where() : SourceLocation{f.source(), 0, 0};
}

}  // namespace ethoarena::automaton
