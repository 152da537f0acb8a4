#pragma once
// Shared by the home-care tests: the shipped scene and model.
#include <filesystem>

#include "ethoarena/homecare/scene_file.hpp"
#include "ethoarena/testing/sanitized.hpp"

namespace ethoarena::homecare::testing {

using ethoarena::testing::kSanitizedBuild;  // ethoarena/testing/sanitized.hpp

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
