#pragma once
/// @file
/// FRIQ's problem presets: the FRIQ set-up (state grids, universes, steepness, quantiser, learning
/// parameters, labels) of every registered environment (registry.hpp), and the FRIQ cart-pole
/// model (docs/friq.md, "Cart-pole"): fixed-resolution 1001-point universes, constant scalings,
/// the rule grid and the action list, as FIVE vague environments and as friq::QModel /
/// five::RuleBase builders. The one home of these numbers: the problems, the cart-pole
/// environment's forces, the golden tests and the benchmarks read them from here.

#include <vector>

#include "ethoarena/five/rule_base.hpp"
#include "ethoarena/five/universe.hpp"
#include "ethoarena/five/vague_environment.hpp"
#include "ethoarena/friq/problem.hpp"
#include "ethoarena/friq/q_model.hpp"

namespace ethoarena::friq::presets {

/// State universes s1..s4: -8:0.016:8, -16:0.032:16, -pi/2:pi/1000:pi/2, -8:0.016:8.
[[nodiscard]] std::vector<five::Universe> cartpole_state_universes();
/// Action universe -4:0.008:4.
[[nodiscard]] five::Universe cartpole_action_universe();
/// The constant scaling (steepness) of every state dimension: 1, 1, 21.485917317405871, 1.
[[nodiscard]] std::vector<double> cartpole_state_scalings();
/// The action dimension's constant scaling (actions - 1) / 2 = 10.
[[nodiscard]] double cartpole_action_scaling();
/// Constant-scaling VEs of the state dimensions (cartpole_state_scalings()).
[[nodiscard]] std::vector<five::VagueEnvironment> cartpole_state_ves();
/// The action VE (cartpole_action_scaling()).
[[nodiscard]] five::VagueEnvironment cartpole_action_ve();
/// The action list -1:0.1:1 (MATLAB colon values).
[[nodiscard]] std::vector<double> cartpole_actions();
/// The possible state values per dimension (FRIQ's rule grid).
[[nodiscard]] std::vector<std::vector<double>> cartpole_state_grids();
/// An empty cart-pole QModel.
[[nodiscard]] QModel cartpole_q_model(QModelOptions options = {});
/// The full 2268-rule grid, last dimension fastest (rule index =
/// ((((i1*3 + i2)*9 + i3)*2 + i4)*21 + ia)), q[index] as consequents (q must have 2268 values); as
/// a QModel.
[[nodiscard]] QModel cartpole_full_grid(const std::vector<double>& q, QModelOptions options = {});
/// The same grid as a plain five::RuleBase (state dims then action), for the reference path.
[[nodiscard]] five::RuleBase cartpole_full_grid_rule_base(const std::vector<double>& q);

/// The FRIQ set-ups of the registered environments, without what the registry holds (name, title,
/// environment, max_episode_steps, reward_threshold: make_problem fills those in).
/// "cartpole": the grids, universes and steepness above, FRIQ's quantiser, the reference learning
/// parameters and Martin's 108-state SARSA table.
[[nodiscard]] Problem cartpole();
/// "cartpole-v1": cartpole()'s state model, two push directions, gamma 0.99, tighter Qdiff bounds.
[[nodiscard]] Problem cartpole_v1();
/// "mountaincar": the FRIQ framework's mountain car grids, nearest-grid quantiser.
[[nodiscard]] Problem mountaincar();
/// "acrobot": the FRIQ framework's acrobot grids, nearest-grid quantiser.
[[nodiscard]] Problem acrobot();

/// FRIQ's cart-pole quantiser (docs/friq.md): sign(x), round(x_dot) clipped to [-1, 1],
/// floor(theta / 3 deg) * 3 deg clipped to +-12 deg, sign(theta_dot).
[[nodiscard]] Observation quantise_cartpole_friq(const Observation& raw);
/// The CartPole-v1 quantiser (docs/friq.md, "CartPole-v1"): FRIQ's, except theta_dot rounded to
/// a multiple of 0.5 rad/s clipped to [-1, 1] (five values instead of its sign).
[[nodiscard]] Observation quantise_cartpole_v1(const Observation& raw);

}  // namespace ethoarena::friq::presets
