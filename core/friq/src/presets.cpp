#include "ethoarena/friq/presets.hpp"

#include <numbers>

#include "ethoarena/common/error.hpp"

namespace ethoarena::friq::presets {

using five::Universe;
using five::VagueEnvironment;

std::vector<Universe> cartpole_state_universes() {
  const double pi = std::numbers::pi;
  return {Universe::colon(-8, 0.016, 8), Universe::colon(-16, 0.032, 16),
          Universe::colon(-pi / 2, pi / 1000, pi / 2), Universe::colon(-8, 0.016, 8)};
}

Universe cartpole_action_universe() {
  return Universe::colon(-4, 0.008, 4);
}

std::vector<double> cartpole_state_scalings() {
  // s3: the reference's steepness of the pole-angle dimension (docs/friq.md, "Cart-pole").
  return {1.0, 1.0, 21.485917317405871, 1.0};
}

double cartpole_action_scaling() {
  return double(cartpole_actions().size() - 1) / 2.0;
}

std::vector<VagueEnvironment> cartpole_state_ves() {
  const auto scaling = cartpole_state_scalings();
  std::vector<VagueEnvironment> ves;
  auto us = cartpole_state_universes();
  for (std::size_t i = 0; i < us.size(); ++i) {
    ves.push_back(VagueEnvironment::constant(std::move(us[i]), scaling[i]));
  }
  return ves;
}

VagueEnvironment cartpole_action_ve() {
  return VagueEnvironment::constant(cartpole_action_universe(), cartpole_action_scaling());
}

std::vector<double> cartpole_actions() {
  return Universe::colon(-1, 0.1, 1).points();
}

std::vector<std::vector<double>> cartpole_state_grids() {
  return {{-1, 1},
          {-1, 0, 1},
          {-0.2094, -0.1571, -0.1047, -0.0524, 0, 0.0524, 0.1047, 0.1571, 0.2094},
          {-1, 1}};
}

QModel cartpole_q_model(QModelOptions options) {
  return QModel(cartpole_state_ves(), cartpole_action_ve(), cartpole_actions(), options);
}

namespace {
template <class Add>
void for_full_grid(const std::vector<double>& q, Add&& add) {
  const auto grids = cartpole_state_grids();
  const auto acts = cartpole_actions();
  const std::size_t total =
      grids[0].size() * grids[1].size() * grids[2].size() * grids[3].size() * acts.size();
  if (q.size() != total) {
    throw Error(ErrorCategory::kValidation, "cartpole_full_grid: q must have 2268 values");
  }
  std::size_t k = 0;
  for (const double s1 : grids[0])
    for (const double s2 : grids[1])
      for (const double s3 : grids[2])
        for (const double s4 : grids[3])
          for (const double a : acts) {
            const double s[] = {s1, s2, s3, s4};
            add(std::span<const double>(s), a, q[k]);
            ++k;
          }
}
}  // namespace

QModel cartpole_full_grid(const std::vector<double>& q, QModelOptions options) {
  QModel m = cartpole_q_model(options);
  for_full_grid(q, [&](std::span<const double> s, double a, double v) { m.add_rule(s, a, v); });
  return m;
}

five::RuleBase cartpole_full_grid_rule_base(const std::vector<double>& q) {
  auto ves = cartpole_state_ves();
  ves.push_back(cartpole_action_ve());
  five::RuleBase rb(std::move(ves));
  for_full_grid(q, [&](std::span<const double> s, double a, double v) {
    const double r[] = {s[0], s[1], s[2], s[3], a};
    rb.add_rule(r, v);
  });
  return rb;
}

}  // namespace ethoarena::friq::presets
