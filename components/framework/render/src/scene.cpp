#include "ethoarena/render/scene.hpp"

#include <algorithm>
#include <cmath>

namespace ethoarena::render {

Rgb anxiety_colour(double anxiety) noexcept {
  const auto a = static_cast<float>(std::clamp(std::isfinite(anxiety) ? anxiety : 0.0, 0.0, 1.0));
  constexpr Rgb kCalm{0.74F, 0.54F, 0.30F};
  constexpr Rgb kAnxious{0.88F, 0.10F, 0.08F};
  return {kCalm.r + (kAnxious.r - kCalm.r) * a, kCalm.g + (kAnxious.g - kCalm.g) * a,
          kCalm.b + (kAnxious.b - kCalm.b) * a};
}

std::array<unsigned char, 3> to_bytes(Rgb colour) noexcept {
  const auto byte = [](float v) {
    return static_cast<unsigned char>(std::lround(std::clamp(v, 0.0F, 1.0F) * 255.0F));
  };
  return {byte(colour.r), byte(colour.g), byte(colour.b)};
}

}  // namespace ethoarena::render
