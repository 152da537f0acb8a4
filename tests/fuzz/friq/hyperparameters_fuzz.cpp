// libFuzzer target for problem files (`ethoarena friq train --problem FILE`): any input either
// sets hyperparameters within their documented ranges or throws ethoarena::Error located at
// file:line:col of that input.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "ethoarena/common/error.hpp"
#include "ethoarena/friq/hyperparameters.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace ethoarena::friq;
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  LearningParameters p;
  LearnerOptions o;
  try {
    parse_hyperparameters(text, "fuzz.txt", p, o);
    if (!(p.alpha >= 0 && p.alpha <= 1 && p.gamma >= 0 && p.gamma <= 1)) __builtin_trap();
    if (!(o.epsilon >= 0 && o.epsilon <= 1) || p.max_steps == 0) __builtin_trap();
    if (!(p.qdiff_pos_boundary >= 0 && p.qdiff_neg_boundary <= 0)) __builtin_trap();
  } catch (const ethoarena::Error& e) {
    if (!e.where() || e.where()->file != "fuzz.txt" || e.where()->line < 1 ||
        e.where()->column < 1)
      __builtin_trap();
  }
  return 0;
}
