#pragma once
/// @file
/// The SST learning environments in the friq registry (docs/friq.md, "Learned behaviour
/// components"): ids `sst-approach-owner`, `sst-fetch-toy`, `sst-wait-at-door`, each with its
/// time limit, reward threshold and FRIQ preset (state grids with linguistic labels, universes,
/// steepness, quantiser, learning parameters). After register_sst_environments(),
/// friq::make_problem, `ethoarena friq envs|train|reduce|eval|show` know them like cart-pole.

#include "ethoarena/friq/problem.hpp"

namespace ethoarena::behaviours {

/// Adds the three environments to the friq registry (idempotent).
void register_sst_environments();

/// The FRIQ presets (without what the registry fills in).
[[nodiscard]] friq::Problem approach_owner_preset();
[[nodiscard]] friq::Problem fetch_toy_preset();
[[nodiscard]] friq::Problem wait_at_door_preset();

/// The linguistic labels of the distance grid {0, 0.6, 1.2, 2.4, 4.8, 8} m: Zero, Contact, Close,
/// Near, Mid, Far (8 m is also what the dog model reports for a person who is not in the room).
[[nodiscard]] const std::vector<double>& distance_grid();

}  // namespace ethoarena::behaviours
