#pragma once
/// @file
/// What the arena's camera shows: core/sst's room and outside view converted into the renderer's
/// plain Scene (the renderer does not know core/sst).

#include "ethoarena/render/scene.hpp"
#include "ethoarena/sst/room.hpp"
#include "ethoarena/sst/world.hpp"

namespace ethoarena::arena {

/// `anxiety` (0–1, from the dog brain's DogAnxietyLevel) colours the dog.
[[nodiscard]] render::Scene to_scene(const sst::Room& room, const sst::Snapshot& view,
                                     double anxiety);

}  // namespace ethoarena::arena
