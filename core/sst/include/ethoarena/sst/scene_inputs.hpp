#pragma once
/// @file
/// The inputs of one Strange Situation Test — room, scenario, dog profile, dog model, seed — and their
/// defaults. The CLI, the in-process run, the distributed run and every component take their
/// defaults from here, so the default scene is named in one place.

#include <cstdint>
#include <filesystem>
#include <string>

namespace ethoarena::sst {

/// What a user chooses for a run. Paths stay as given (reports name them verbatim); an empty path
/// means the default of default_scene_inputs().
struct SceneInputs {
  std::string scenario;  ///< scenario script
  std::string profile;   ///< dog profile file
  std::string model;     ///< dog model file (lists the rule bases)
  std::string room;      ///< room geometry (sst::Room::load)
  std::uint64_t seed = 1;

  /// A copy with every empty path replaced by its default (the scenes directory is only looked
  /// up when a default is needed).
  [[nodiscard]] SceneInputs with_defaults() const;
};

/// scenes/sst/standard.scenario, scenes/sst/profiles/typical.profile, scenes/sst/dog.model,
/// scenes/sst/room.scene.
[[nodiscard]] SceneInputs default_scene_inputs();

/// Locates the scenes/ directory: $ETHOARENA_SCENES if set, else the first `scenes/` that holds
/// `sst/dog.model` walking up from the running executable's directory (build/bin → the source
/// tree; <prefix>/bin → <prefix>/share/ethoarena/scenes), else the source tree this library was
/// built from. Throws ethoarena::Error (kIo) when none exists.
[[nodiscard]] std::filesystem::path find_scenes_dir();

}  // namespace ethoarena::sst
