// libFuzzer target for the rule-table (rule-base CSV) reader: any input either parses or throws
// ethoarena::Error with a file:line location; what parses writes back (to_csv) and reads again
// to the same names and the same doubles bit for bit. The observation-table variant of the same
// reader gets the same input.
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string_view>

#include "ethoarena/common/error.hpp"
#include "ethoarena/five/rule_table.hpp"

namespace {

bool same_bits(double a, double b) {
  return std::memcmp(&a, &b, sizeof a) == 0 || (a != a && b != b);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using ethoarena::five::parse_rule_table;
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    const auto table = parse_rule_table(text, "fuzz.csv");
    if (table.lines.size() != table.rows()) __builtin_trap();
    const auto again = parse_rule_table(ethoarena::five::to_csv(table), "again.csv");
    if (again.names != table.names || again.values.size() != table.values.size()) __builtin_trap();
    for (std::size_t i = 0; i < table.values.size(); ++i) {
      if (!same_bits(again.values[i], table.values[i])) __builtin_trap();
    }
  } catch (const ethoarena::Error& e) {
    if (!e.where() || e.where()->file != "fuzz.csv" || e.where()->line < 1) __builtin_trap();
  }
  // The same reader for observations (`five eval --obs-file`): parse or a located error.
  try {
    const auto table = ethoarena::five::parse_observation_table(text, "obs.csv");
    if (table.lines.size() != table.rows()) __builtin_trap();
    if (table.columns == 0 && table.rows() != 0) __builtin_trap();
  } catch (const ethoarena::Error& e) {
    if (!e.where() || e.where()->file != "obs.csv" || e.where()->line < 1) __builtin_trap();
  }
  return 0;
}
