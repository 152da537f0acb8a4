#pragma once
/// @file
/// Where the scenes/ directory (rule bases, scenarios, scene files) is, for every scene: the SST
/// looks for `sst/dog.model`, the home-care scene for `homecare/apartment.home`.

#include <filesystem>
#include <string_view>

namespace ethoarena {

/// $ETHOARENA_SCENES if set (it must hold `marker`), else the first `scenes/` (or
/// `share/ethoarena/scenes/`) holding `marker` walking up from the running executable's directory,
/// else `source_scenes` (the source tree a library was built from; may be empty). Throws
/// ethoarena::Error (kIo) naming the marker when none exists.
[[nodiscard]] std::filesystem::path find_scenes_dir(std::string_view marker,
                                                    std::string_view source_scenes);

}  // namespace ethoarena
