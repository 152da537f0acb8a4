#include "ethoarena/friq/presets.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <numbers>
#include <utility>

#include "ethoarena/common/error.hpp"
#include "ethoarena/five/colon.hpp"
#include "ethoarena/friq/environments.hpp"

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

namespace {

double sign(double v) {
  return v > 0 ? 1.0 : (v < 0 ? -1.0 : 0.0);
}
double deg2rad(double deg) {
  return deg * std::numbers::pi / 180.0;
}

std::vector<std::string> action_labels(std::size_t count) {
  // AN10 … AN1, Z, AP1 … AP10 for 21 actions, as dissertation Tables 1-5.
  std::vector<std::string> labels;
  const auto half = static_cast<int>(count / 2);
  for (int i = -half; i <= half; ++i) {
    labels.push_back(i == 0 ? "Z" : (i < 0 ? "AN" : "AP") + std::to_string(std::abs(i)));
  }
  return labels;
}

/// The FRIQ framework's action dimension of mountain car and acrobot: values -1, 0, 1, insertion
/// epsilon 1, steepness 1, universe -2:0.1:2.
Dimension framework_actions(std::string description, std::vector<std::string> labels) {
  return {"a", std::move(description),      {-1.0, 0.0, 1.0}, 1.0,
          1.0, five::colon(-2.0, 0.1, 2.0), std::move(labels)};
}

/// The FRIQ framework's generic quantiser: nearest grid value by index arithmetic.
Quantiser nearest_grid_quantiser(std::vector<Dimension> states) {
  return [states = std::move(states)](const Observation& raw) {
    Observation out(raw.size());
    for (std::size_t i = 0; i < raw.size() && i < states.size(); ++i) {
      const auto& values = states[i].values;
      const double step = states[i].insertion_epsilon;
      const double where_real = std::round((raw[i] + std::abs(values.front())) / step);
      const auto last = static_cast<double>(values.size() - 1);
      const double clamped = std::isnan(where_real) ? 0.0 : std::clamp(where_real, 0.0, last);
      out[i] = values[static_cast<std::size_t>(clamped)];
    }
    return out;
  };
}

}  // namespace

Problem cartpole() {
  Problem p;
  const auto grids = presets::cartpole_state_grids();
  const auto universes = presets::cartpole_state_universes();
  const auto scalings = presets::cartpole_state_scalings();
  const std::array<std::pair<const char*, const char*>, 4> names{{
      {"s1", "shift of the cart"},
      {"s2", "velocity of the cart"},
      {"s3", "angular offset of the pole"},
      {"s4", "angular velocity of the pole"},
  }};
  const std::array<std::vector<std::string>, 4> labels{{
      {"N", "P"},
      {"N", "Z", "P"},
      {"N12", "N9", "N6", "N3", "Z", "P3", "P6", "P9", "P12"},
      {"N", "P"},
  }};
  // FRIQ's statediv per dimension; each exceeds half its grid gap, so new rules always sit on the
  // grid (no mid-points are inserted).
  const std::array<double, 4> insertion_epsilon{2.0, 1.0, 0.0524, 2.0};
  for (std::size_t i = 0; i < 4; ++i) {
    p.states.push_back({names[i].first, names[i].second, grids[i], insertion_epsilon[i],
                        scalings[i], universes[i].points(), labels[i]});
  }
  const auto actions = presets::cartpole_actions();
  p.action = {"a",
              "compensation action of the cart",
              actions,
              0.1,
              presets::cartpole_action_scaling(),
              presets::cartpole_action_universe().points(),
              action_labels(actions.size())};
  p.quantise = quantise_cartpole_friq;
  p.parameters = LearningParameters{};
  // Martin's discrete demo: 108 states (9 angles from -12 to 12 degrees), sign of x, x_dot and
  // theta_dot, start [0, 0, 0, 0.01] (or FRIQ's start).
  // MATLAB's deg2rad is (pi/180)*x, rounded differently from x*pi/180.
  const auto matlab_deg2rad = [](double deg) { return (std::numbers::pi / 180) * deg; };
  const double x3div = (matlab_deg2rad(12) - matlab_deg2rad(-12)) / 8.0;
  p.table_baseline = TableBaseline{{{-1.0, 1.0},
                                    {-1.0, 0.0, 1.0},
                                    five::colon(matlab_deg2rad(-12), x3div, matlab_deg2rad(12)),
                                    {-1.0, 1.0}},
                                   {true, true, false, true},
                                   [](bool martin_start) -> std::unique_ptr<Environment> {
                                     return std::make_unique<CartPoleFriq>(
                                         martin_start ? std::array<double, 4>{0.0, 0.0, 0.0, 0.01}
                                                      : std::array<double, 4>{1.0, 0.0, 0.0, 0.0});
                                   }};
  return p;
}

Problem cartpole_v1() {
  Problem p = cartpole();
  p.table_baseline.reset();
  p.action = {"a",
              "push direction",
              {-1.0, 1.0},
              2.0,
              0.5,
              five::colon(-4.0, 0.008, 4.0),
              {"LEFT", "RIGHT"}};
  // The angular velocity as five values (-1, -0.5, 0, 0.5, 1 rad/s) instead of its sign: with the
  // sign alone the best base of the set-up below reached a mean return of 456 over 100 evaluation
  // episodes, below Gymnasium's 475 (docs/friq.md, "CartPole-v1").
  Dimension& s4 = p.states[3];
  s4.values = {-1.0, -0.5, 0.0, 0.5, 1.0};
  s4.insertion_epsilon = 0.5;  // above half the gap: new rules sit on the grid
  s4.labels = {"N2", "N1", "Z", "P1", "P2"};
  p.quantise = quantise_cartpole_v1;
  p.parameters.gamma = 0.99;
  p.parameters.qdiff_pos_boundary = 0.5;
  p.parameters.qdiff_neg_boundary = -0.5;
  p.parameters.qdiff_final_tolerance = 5.0;
  // Gymnasium's +1 on every step, the failing one included, gives no failure signal unless the
  // target of a terminating step is r alone; and with q = 0 everywhere the greedy learner repeats
  // its first action (its Q only grows), so the corners start at the largest return 1/(1 - gamma).
  p.parameters.bootstrap_terminal = false;
  p.parameters.initial_q = 100.0;
  return p;
}

Problem mountaincar() {
  Problem p;
  const double x1div = (0.55 - (-1.5)) / 10.0;
  const double x2div = (0.07 - (-0.07)) / 5.0;
  p.states = {
      {"pos",
       "car position",
       five::colon(-1.5, x1div, 0.5),
       x1div,
       1.0,
       five::colon(-2.0, 0.1, 2.0),
       {"LEFT8", "LEFT7", "LEFT6", "LEFT5", "LEFT4", "LEFT3", "LEFT2", "LEFT1", "RIGHT1",
        "RIGHT2"}},
      {"vel",
       "car velocity",
       five::colon(-0.07, x2div, 0.07),
       x2div,
       1.0,
       five::colon(-0.1, 0.005, 0.1),
       {"LEFT3", "LEFT2", "LEFT1", "RIGHT1", "RIGHT2", "RIGHT3"}},
  };
  p.action = framework_actions("force to apply", {"LEFT", "STOPPED", "RIGHT"});
  p.quantise = nearest_grid_quantiser(p.states);
  p.success = Success::kReachGoal;
  p.parameters = {.alpha = 0.5,
                  .gamma = 1.0,
                  .epsilon = 0.01,
                  .qdiff_pos_boundary = 1.0,
                  .qdiff_neg_boundary = -4.0,
                  .qdiff_final_tolerance = 500.0,
                  .max_episodes = 1000};
  return p;
}

Problem acrobot() {
  Problem p;
  constexpr double pi = std::numbers::pi;
  const double div = 0.785398163397448;
  const auto angles = five::linspace(-pi / 2, pi / 2, 5);
  const auto speeds = five::linspace(-pi / 4, pi / 4, 3);
  const std::vector<std::string> angle_labels{"N2", "N1", "Z", "P1", "P2"};
  const std::vector<std::string> speed_labels{"N", "Z", "P"};
  p.states = {
      {"th1", "angle of link 1", angles, div, 1.0, five::colon(-2.0, 0.1, 2.0), angle_labels},
      {"th2", "angle of link 2", angles, div, 1.0, five::colon(-2.0, 0.1, 2.0), angle_labels},
      {"dth1", "angular velocity of link 1", speeds, div, 1.0, five::colon(-1.0, 0.05, 1.0),
       speed_labels},
      {"dth2", "angular velocity of link 2", speeds, div, 1.0, five::colon(-1.0, 0.05, 1.0),
       speed_labels},
  };
  p.action = framework_actions("torque", {"NEG", "ZERO", "POS"});
  p.quantise = nearest_grid_quantiser(p.states);
  p.success = Success::kReachGoal;
  p.parameters = {.alpha = 0.5,
                  .gamma = 1.0,
                  .epsilon = 0.001,
                  .qdiff_pos_boundary = 1.0,
                  .qdiff_neg_boundary = -200.0,
                  .qdiff_final_tolerance = 50.0,
                  .max_episodes = 1000};
  return p;
}

Observation quantise_cartpole_friq(const Observation& raw) {
  if (raw.size() != 4)
    throw Error(ErrorCategory::kValidation, "cart-pole observations have 4 values");
  const double three = deg2rad(3.0);
  const double twelve = deg2rad(12.0);
  Observation s(4);
  s[0] = std::clamp(sign(raw[0]), -1.0, 1.0);
  s[1] = std::clamp(std::round(raw[1]), -1.0, 1.0);
  s[2] = std::floor(raw[2] / three) * three;
  if (s[2] > twelve) s[2] = twelve;
  if (s[2] < -twelve) s[2] = -twelve;
  s[3] = std::clamp(sign(raw[3]), -1.0, 1.0);
  return s;
}

Observation quantise_cartpole_v1(const Observation& raw) {
  Observation s = quantise_cartpole_friq(raw);
  s[3] = std::clamp(std::round(raw[3] / 0.5) * 0.5, -1.0, 1.0);
  return s;
}

}  // namespace ethoarena::friq::presets
