#include "ethoarena/automaton/model_file.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <sstream>

#include "ethoarena/automaton/five_transition.hpp"
#include "ethoarena/common/parse_number.hpp"
#include "ethoarena/common/printable.hpp"
#include "ethoarena/common/staged_output.hpp"

namespace ethoarena::automaton {

ModelFile read_model_file(const std::filesystem::path& file,
                          const std::vector<std::string_view>& extra_keywords) {
  ModelFile m;
  m.file = file;
  const std::string text = read_file(file, kMaxModelFileBytes);
  const std::string name = file.string();
  const auto dir = file.parent_path();
  std::string expected;
  for (const auto k : extra_keywords)
    expected += fmt::format("{}, ", k);
  expected += "state or alias";
  std::istringstream in(text);
  int line_no = 0;
  for (std::string raw; std::getline(in, raw);) {
    ++line_no;
    if (const auto h = raw.find('#'); h != std::string::npos) raw.resize(h);
    std::istringstream ws(raw);
    std::vector<std::string> w;
    for (std::string s; ws >> s;)
      w.push_back(s);
    if (w.empty()) continue;
    const SourceLocation where{name, line_no, 0};
    auto fail = [&](const std::string& msg) { return Error(ErrorCategory::kParse, where, msg); };
    auto number = [&](const std::string& s) {
      const auto v = parse_finite(s);
      if (!v) throw fail(fmt::format("expected a number, got '{}'", printable(s)));
      return *v;
    };
    if (std::find(extra_keywords.begin(), extra_keywords.end(), w[0]) != extra_keywords.end()) {
      m.extra.push_back({std::move(w), where});
    } else if (w[0] == "state") {
      if (w.size() != 5 && w.size() != 7) {
        throw fail("expected 'state <Name> <rule base file> level|rate <speed> [initial <v>]'");
      }
      StateSpec spec;
      spec.name = w[1];
      spec.where = where;
      if (w[3] == "level")
        spec.mode = UpdateMode::kLevel;
      else if (w[3] == "rate")
        spec.mode = UpdateMode::kRate;
      else
        throw fail(fmt::format("expected level or rate, got '{}'", printable(w[3])));
      spec.speed = number(w[4]);
      if (w.size() == 7) {
        if (w[5] != "initial")
          throw fail(fmt::format("expected 'initial', got '{}'", printable(w[5])));
        spec.initial = number(w[6]);
      }
      m.states.push_back({std::move(spec), load_five_transition(dir / w[2])});
    } else if (w[0] == "alias") {
      if (w.size() != 3) throw fail("expected 'alias <name> <variable>'");
      m.aliases.push_back({w[1], w[2], where});
    } else {
      throw fail(fmt::format("unknown statement '{}' (expected {})", printable(w[0]), expected));
    }
  }
  return m;
}

void install(ModelFile model, Automaton& a) {
  for (const auto& al : model.aliases)
    a.add_alias(al.alias, al.target, al.where);
  for (auto& s : model.states) {
    const std::string out = output_name(*s.rule);
    const bool aliased =
        std::any_of(model.aliases.begin(), model.aliases.end(),
                    [&](const auto& p) { return p.alias == out && p.target == s.spec.name; });
    if (out != s.spec.name && !aliased) {
      throw Error(ErrorCategory::kValidation, output_location(*s.rule),
                  fmt::format("output variable '{}' is not state '{}' (nor an alias of it)", out,
                              s.spec.name));
    }
    a.add_state(std::move(s.spec), std::move(s.rule));
  }
}

}  // namespace ethoarena::automaton
