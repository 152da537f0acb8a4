#include "ethoarena/sst/scene_inputs.hpp"

#include "ethoarena/common/error.hpp"
#include "ethoarena/common/scenes_dir.hpp"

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
#ifdef ETHOARENA_SST_SOURCE_SCENES
  return ethoarena::find_scenes_dir("sst/dog.model", ETHOARENA_SST_SOURCE_SCENES);
#else
  return ethoarena::find_scenes_dir("sst/dog.model", "");
#endif
}

}  // namespace ethoarena::sst
