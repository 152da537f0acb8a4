#include "ethoarena/sst/scene_inputs.hpp"

#include <fmt/format.h>

#include <cstdlib>
#include <system_error>

#include "ethoarena/common/error.hpp"

namespace ethoarena::sst {

SceneInputs default_scene_inputs() {
  const std::filesystem::path sst = find_scenes_dir() / "sst";
  return {.scenario = (sst / "standard.scenario").string(),
          .profile = (sst / "profiles" / "typical.profile").string(),
          .model = (sst / "dog.model").string(),
          .room = (sst / "room.scene").string()};
}

SceneInputs SceneInputs::with_defaults() const {
  if (!scenario.empty() && !profile.empty() && !model.empty() && !room.empty()) return *this;
  const SceneInputs defaults = default_scene_inputs();
  SceneInputs out = *this;
  if (out.scenario.empty()) out.scenario = defaults.scenario;
  if (out.profile.empty()) out.profile = defaults.profile;
  if (out.model.empty()) out.model = defaults.model;
  if (out.room.empty()) out.room = defaults.room;
  return out;
}

std::filesystem::path find_scenes_dir() {
  namespace fs = std::filesystem;
  auto ok = [](const fs::path& p) {
    std::error_code ec;
    return fs::exists(p / "sst" / "dog.model", ec);
  };
  if (const char* env = std::getenv("ETHOARENA_SCENES"); env && *env) {
    if (!ok(env)) {
      throw Error(ErrorCategory::kIo, fmt::format("ETHOARENA_SCENES={} has no sst/dog.model", env));
    }
    return env;
  }
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    for (fs::path dir = exe.parent_path(); !dir.empty(); dir = dir.parent_path()) {
      if (ok(dir / "scenes")) return dir / "scenes";
      if (ok(dir / "share" / "ethoarena" / "scenes")) return dir / "share" / "ethoarena" / "scenes";
      if (dir == dir.parent_path()) break;
    }
  }
#ifdef ETHOARENA_SST_SOURCE_SCENES
  if (ok(ETHOARENA_SST_SOURCE_SCENES)) return ETHOARENA_SST_SOURCE_SCENES;
#endif
  throw Error(ErrorCategory::kIo,
              "cannot find the scenes directory (sst/dog.model): set ETHOARENA_SCENES");
}

}  // namespace ethoarena::sst
