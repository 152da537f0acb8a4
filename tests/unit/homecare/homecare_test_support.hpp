#pragma once
// Shared by the home-care tests: the shipped scene and model.
#include <filesystem>

#include "ethoarena/homecare/scene_file.hpp"

namespace ethoarena::homecare::testing {

/// True in the AddressSanitizer build (deploy/test.sh, stage 2): a simulated day costs ~22 s there,
/// so the multi-day runs skip themselves (the Release build runs them; the one-day target runs
/// take the same code paths under the sanitizers).
#if defined(__SANITIZE_ADDRESS__)
inline constexpr bool kSanitizedBuild = true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
inline constexpr bool kSanitizedBuild = true;
#else
inline constexpr bool kSanitizedBuild = false;
#endif
#else
inline constexpr bool kSanitizedBuild = false;
#endif

inline std::filesystem::path scenes() {
  return std::filesystem::path(ETHOARENA_SOURCE_DIR) / "scenes" / "homecare";
}
inline std::filesystem::path scene_file() {
  return scenes() / "apartment.home";
}
inline std::filesystem::path model_file() {
  return scenes() / "robot.model";
}
inline const Scene& scene() {
  static const Scene s = load_scene(scene_file());
  return s;
}

}  // namespace ethoarena::homecare::testing
