#include "ethoarena/friq/problem.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <utility>

#include "ethoarena/common/error.hpp"
#include "ethoarena/five/colon.hpp"
#include "ethoarena/friq/environments.hpp"
#include "ethoarena/friq/presets.hpp"

namespace ethoarena::friq {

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

Problem cartpole() {
  Problem p;
  p.name = "cartpole";
  p.title = "FRIQ cart-pole (Barto-Sutton-Anderson, 21 graded forces, start [1, 0, 0, 0])";
  p.make_environment = [] { return std::make_unique<CartPoleFriq>(); };
  // Grids, universes and steepness come from five::presets, their one home.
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
  p.name = "cartpole-v1";
  p.table_baseline.reset();
  p.title = "Gymnasium CartPole-v1 (+-10 N, 2.4 m / 12 deg, +1 per step, 500 steps)";
  p.make_environment = [] { return std::make_unique<CartPoleV1>(); };
  p.action = {"a",
              "push direction",
              {-1.0, 1.0},
              2.0,
              0.5,
              five::colon(-4.0, 0.008, 4.0),
              {"LEFT", "RIGHT"}};
  p.parameters.gamma = 0.99;
  p.parameters.qdiff_pos_boundary = 0.5;
  p.parameters.qdiff_neg_boundary = -0.5;
  p.parameters.qdiff_final_tolerance = 5.0;
  p.parameters.reward_good_above = 475.0;
  p.parameters.max_steps = 500;
  return p;
}

Problem mountaincar() {
  Problem p;
  p.name = "mountaincar";
  p.title = "FRIQ mountain car (-10 per step, +1000 at position 0.45)";
  p.make_environment = [] { return std::make_unique<MountainCar>(); };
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
  p.action = {"a",
              "force to apply",
              {-1.0, 0.0, 1.0},
              1.0,
              1.0,
              five::colon(-2.0, 0.1, 2.0),
              {"LEFT", "STOPPED", "RIGHT"}};
  p.quantise = nearest_grid_quantiser(p.states);
  p.parameters.alpha = 0.5;
  p.parameters.gamma = 1.0;
  p.parameters.epsilon = 0.01;
  p.parameters.qdiff_pos_boundary = 1.0;
  p.parameters.qdiff_neg_boundary = -4.0;
  p.parameters.qdiff_final_tolerance = 500.0;
  p.parameters.reward_good_above = -5000.0;
  p.parameters.max_steps = 1000;
  p.parameters.max_episodes = 1000;
  return p;
}

Problem acrobot() {
  Problem p;
  p.name = "acrobot";
  p.title = "FRIQ acrobot (-10 per step, +1000 when the tip reaches height +1)";
  p.make_environment = [] { return std::make_unique<Acrobot>(); };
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
  p.action = {"a",
              "torque",
              {-1.0, 0.0, 1.0},
              1.0,
              1.0,
              five::colon(-2.0, 0.1, 2.0),
              {"NEG", "ZERO", "POS"}};
  p.quantise = nearest_grid_quantiser(p.states);
  p.parameters.alpha = 0.5;
  p.parameters.gamma = 1.0;
  p.parameters.epsilon = 0.001;
  p.parameters.qdiff_pos_boundary = 1.0;
  p.parameters.qdiff_neg_boundary = -200.0;
  p.parameters.qdiff_final_tolerance = 50.0;
  p.parameters.reward_good_above = 0.0;
  p.parameters.max_steps = 1000;
  p.parameters.max_episodes = 1000;
  return p;
}

}  // namespace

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

std::unique_ptr<Environment> Problem::environment() const {
  return std::make_unique<TimeLimit>(make_environment(), parameters.max_steps);
}

namespace {

/// The registry of built-in problems: name -> factory (Gymnasium's `make` table).
struct Registered {
  std::string_view name;
  Problem (*make)();
};
constexpr std::array<Registered, 4> kRegistry{{{"cartpole", cartpole},
                                               {"cartpole-v1", cartpole_v1},
                                               {"mountaincar", mountaincar},
                                               {"acrobot", acrobot}}};

}  // namespace

std::vector<std::string> problem_names() {
  std::vector<std::string> names;
  for (const auto& r : kRegistry)
    names.emplace_back(r.name);
  return names;
}

Problem make_problem(std::string_view name) {
  for (const auto& r : kRegistry) {
    if (r.name == name) return r.make();
  }
  std::string known;
  for (const auto& n : problem_names())
    known += (known.empty() ? "" : ", ") + n;
  throw Error(ErrorCategory::kValidation,
              "unknown environment '" + std::string(name) + "' (known: " + known + ")");
}

}  // namespace ethoarena::friq
