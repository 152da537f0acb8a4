// libFuzzer target for the FIVE text parsers (FLL rule bases and numeric rule tables): any input
// must either parse or throw ethoarena::Error; what parses must round-trip and compile without UB.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string_view>
#include <vector>

#include "ethoarena/common/error.hpp"
#include "ethoarena/five/linguistic.hpp"
#include "ethoarena/five/rule_table.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    const auto rb = ethoarena::five::parse_fll(text, "fuzz.fll");
    const auto again = ethoarena::five::parse_fll(ethoarena::five::to_fll(rb), "fuzz2.fll");
    if (!(again == rb)) __builtin_trap();
    if (!rb.outputs.empty() && !rb.inputs.empty() && rb.inputs.size() <= 4) {
      bool small = true;
      for (const auto& v : rb.inputs) {
        small = small && (!v.points || *v.points <= 5000) &&
                (!v.colon || ((*v.colon)[2] - (*v.colon)[0]) / (*v.colon)[1] <= 5000);
      }
      if (small) {
        try {
          const auto r = rb.compile(0);
          std::vector<double> x;
          for (const auto& v : rb.inputs)
            x.push_back((v.min + v.max) / 2);
          (void)r.conclude(x);
        } catch (const ethoarena::Error&) {
        }
      }
    }
  } catch (const ethoarena::Error&) {
  }
  try {
    (void)ethoarena::five::parse_rule_table(text, "fuzz.csv");
  } catch (const ethoarena::Error&) {
  }
  return 0;
}
