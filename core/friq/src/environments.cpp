#include "ethoarena/friq/environments.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "ethoarena/common/error.hpp"
#include "ethoarena/friq/presets.hpp"

namespace ethoarena::friq {

namespace {

// The action as an index into the environment's action values.
std::size_t check_action(std::int64_t action, const Discrete& space) {
  if (!space.contains(action)) {
    throw Error(ErrorCategory::kValidation, "action " + std::to_string(action) +
                                                " not in Discrete(" + std::to_string(space.n) +
                                                ", start=" + std::to_string(space.start) + ")");
  }
  return static_cast<std::size_t>(action - space.start);
}

Observation observation_of(const auto& state) {
  return {state.begin(), state.end()};
}

constexpr double kInf = std::numeric_limits<double>::infinity();

double deg2rad(double deg) {
  return deg * std::numbers::pi / 180.0;
}

}  // namespace

// ---- TimeLimit -------------------------------------------------------------------------------

TimeLimit::TimeLimit(std::unique_ptr<Environment> inner, std::size_t max_steps)
    : inner_(std::move(inner)), max_steps_(max_steps) {
  if (!inner_) throw Error(ErrorCategory::kValidation, "TimeLimit needs an environment");
  if (max_steps_ == 0) throw Error(ErrorCategory::kValidation, "TimeLimit needs max_steps > 0");
}

ResetResult TimeLimit::reset(std::optional<std::uint64_t> seed) {
  elapsed_ = 0;
  return inner_->reset(seed);
}

StepResult TimeLimit::step(std::int64_t action) {
  StepResult result = inner_->step(action);
  ++elapsed_;
  if (elapsed_ >= max_steps_ && !result.terminated) result.truncated = true;
  return result;
}

// ---- FRIQ / Martin cart-pole -----------------------------------------------------------------

CartPoleFriq::CartPoleFriq(std::array<double, 4> start)
    : start_(start), state_(start), actions_(presets::cartpole_actions()) {}

Discrete CartPoleFriq::action_space() const {
  return {static_cast<std::int64_t>(actions_.size()), 0};
}

Box CartPoleFriq::observation_space() const {
  const double theta = 2 * deg2rad(45.0);
  return Box::of({-8.0, -kInf, -theta, -kInf}, {8.0, kInf, theta, kInf});
}

ResetResult CartPoleFriq::reset(std::optional<std::uint64_t> /*seed*/) {
  state_ = start_;
  return {observation_of(state_), {}};
}

std::array<double, 4> CartPoleFriq::dynamics(const std::array<double, 4>& s, double action) {
  constexpr double g = 9.8;
  constexpr double mass_cart = 1.0;
  constexpr double mass_pole = 0.1;
  constexpr double total_mass = mass_cart + mass_pole;
  constexpr double length = 0.5;  // half the pole length
  constexpr double pole_mass_length = mass_pole * length;
  constexpr double force_mag = 10.0;
  constexpr double tau = 0.02;
  constexpr double four_thirds = 4.0 / 3.0;
  const auto [x, x_dot, theta, theta_dot] = s;
  const double force = force_mag * action;
  const double temp =
      (force + pole_mass_length * theta_dot * theta_dot * std::sin(theta)) / total_mass;
  const double theta_acc =
      (g * std::sin(theta) - std::cos(theta) * temp) /
      (length * (four_thirds - mass_pole * std::cos(theta) * std::cos(theta) / total_mass));
  const double x_acc = temp - pole_mass_length * theta_acc * std::cos(theta) / total_mass;
  return {x + tau * x_dot, x_dot + tau * x_acc, theta + tau * theta_dot,
          theta_dot + tau * theta_acc};
}

StepResult CartPoleFriq::step(std::int64_t action) {
  state_ = dynamics(state_, actions_[check_action(action, action_space())]);
  const auto [x, x_dot, theta, theta_dot] = state_;
  StepResult result;
  result.observation.assign(state_.begin(), state_.end());
  const double limit = deg2rad(45.0);
  if (x < -4.0 || x > 4.0 || theta < -limit || theta > limit) {
    result.reward = -10000.0 - 50.0 * std::abs(x) - 100.0 * std::abs(theta);
    result.terminated = true;
  } else {
    // 10 - 10*|10*theta|^2 - 5*|x| - 10*theta_dot: theta_dot is signed in the reference.
    const double t = std::abs(10.0 * theta);
    result.reward = 10.0 - 10.0 * (t * t) - 5.0 * std::abs(x) - 10.0 * theta_dot;
  }
  (void)x_dot;
  return result;
}

// ---- Gymnasium CartPole-v1 -------------------------------------------------------------------

CartPoleV1::CartPoleV1() = default;

Box CartPoleV1::observation_space() const {
  // Gymnasium: high = [x_threshold * 2, float32 max, theta_threshold_radians * 2, float32 max] as
  // float32.
  const double max = std::numeric_limits<float>::max();
  const double x = static_cast<float>(2.4 * 2);
  const double theta = static_cast<float>(12 * 2 * std::numbers::pi / 360 * 2);
  return Box::of({-x, -max, -theta, -max}, {x, max, theta, max});
}

ResetResult CartPoleV1::reset(std::optional<std::uint64_t> seed) {
  if (seed) rng_.seed(*seed);
  for (double& v : state_) {
    const double u = static_cast<double>(rng_() >> 11) * 0x1.0p-53;
    v = -0.05 + 0.1 * u;
  }
  terminated_ = false;
  steps_beyond_terminated_ = false;
  ResetResult result;
  for (const double v : state_)
    result.observation.push_back(static_cast<float>(v));
  return result;
}

StepResult CartPoleV1::step(std::int64_t action) {
  action = static_cast<std::int64_t>(check_action(action, action_space()));
  constexpr double gravity = 9.8;
  constexpr double masscart = 1.0;
  constexpr double masspole = 0.1;
  constexpr double total_mass = masspole + masscart;
  constexpr double length = 0.5;
  constexpr double polemass_length = masspole * length;
  constexpr double force_mag = 10.0;
  constexpr double tau = 0.02;
  const double theta_threshold = 12 * 2 * std::numbers::pi / 360;
  constexpr double x_threshold = 2.4;
  auto [x, x_dot, theta, theta_dot] = state_;
  const double force = action == 1 ? force_mag : -force_mag;
  const double costheta = std::cos(theta);
  const double sintheta = std::sin(theta);
  const double temp = (force + polemass_length * (theta_dot * theta_dot) * sintheta) / total_mass;
  const double thetaacc = (gravity * sintheta - costheta * temp) /
                          (length * (4.0 / 3.0 - masspole * (costheta * costheta) / total_mass));
  const double xacc = temp - polemass_length * thetaacc * costheta / total_mass;
  x = x + tau * x_dot;
  x_dot = x_dot + tau * xacc;
  theta = theta + tau * theta_dot;
  theta_dot = theta_dot + tau * thetaacc;
  state_ = {x, x_dot, theta, theta_dot};
  StepResult result;
  for (const double v : state_)
    result.observation.push_back(static_cast<float>(v));
  result.terminated =
      x < -x_threshold || x > x_threshold || theta < -theta_threshold || theta > theta_threshold;
  if (!result.terminated) {
    result.reward = 1.0;
  } else if (!terminated_) {
    terminated_ = true;
    result.reward = 1.0;
  } else {
    steps_beyond_terminated_ = true;
    result.reward = 0.0;
  }
  return result;
}

// ---- Mountain car ----------------------------------------------------------------------------

MountainCar::MountainCar() = default;

Box MountainCar::observation_space() const {
  return Box::of({-1.5, -0.07}, {0.6, 0.07});
}

ResetResult MountainCar::reset(std::optional<std::uint64_t> /*seed*/) {
  state_ = {-0.5, 0.0};
  return {observation_of(state_), {}};
}

StepResult MountainCar::step(std::int64_t action) {
  const double force = actions_[check_action(action, action_space())];
  const auto [position, speed] = state_;
  double speed_next = (speed + 0.001 * force + -0.0025 * std::cos(3.0 * position)) * 0.999;
  if (speed_next < -0.07) speed_next = -0.07;
  if (speed_next > 0.07) speed_next = 0.07;
  double position_next = position + speed_next;
  if (position_next <= -1.5) {
    position_next = -1.5;
    speed_next = 0.0;
  }
  state_ = {position_next, speed_next};
  StepResult result;
  result.observation.assign(state_.begin(), state_.end());
  result.terminated = position_next >= 0.45;
  result.reward = result.terminated ? 1000.0 : -10.0;
  return result;
}

// ---- Acrobot ---------------------------------------------------------------------------------

Acrobot::Acrobot() = default;

Box Acrobot::observation_space() const {
  constexpr double pi = std::numbers::pi;
  return Box::of({-pi, -pi, -4 * pi, -9 * pi}, {pi, pi, 4 * pi, 9 * pi});
}

ResetResult Acrobot::reset(std::optional<std::uint64_t> /*seed*/) {
  state_ = {0.0, 0.0, 0.0, 0.0};
  return {observation_of(state_), {}};
}

StepResult Acrobot::step(std::int64_t action) {
  const std::size_t index = check_action(action, action_space());
  constexpr double pi = std::numbers::pi;
  constexpr double max_speed1 = 4 * pi;
  constexpr double max_speed2 = 9 * pi;
  constexpr double m1 = 1.0, m2 = 1.0, l1 = 1.0, lc1 = 0.5, lc2 = 0.5, i1 = 1.0, i2 = 1.0;
  constexpr double g = 9.8;
  constexpr double dt = 0.05;
  auto [theta1, theta2, theta1_dot, theta2_dot] = state_;
  const double torque = actions_[index];
  const double d1 =
      m1 * lc1 * lc1 + m2 * (l1 * l1 + lc2 * lc2 + 2 * l1 * lc2 * std::cos(theta2)) + i1 + i2;
  const double d2 = m2 * (lc2 * lc2 + l1 * lc2 * std::cos(theta2)) + i2;
  const double phi2 = m2 * lc2 * g * std::cos(theta1 + theta2 - pi / 2);
  const double phi1 =
      -m2 * l1 * lc2 * theta2_dot * std::sin(theta2) * (theta2_dot - 2 * theta1_dot) +
      (m1 * lc1 + m2 * l1) * g * std::cos(theta1 - pi / 2) + phi2;
  double accel2 =
      torque + phi1 * (d2 / d1) - m2 * l1 * lc2 * theta1_dot * theta1_dot * std::sin(theta2) - phi2;
  accel2 = accel2 / (m2 * lc2 * lc2 + i2 - (d2 * d2 / d1));
  const double accel1 = -(d2 * accel2 + phi1) / d1;
  // Four Euler sub-steps with the accelerations of the step start (Martin's / Adam White's loop).
  for (int i = 0; i < 4; ++i) {
    theta1_dot = std::clamp(theta1_dot + accel1 * dt, -max_speed1, max_speed1);
    theta1 = theta1 + theta1_dot * dt;
    theta2_dot = std::clamp(theta2_dot + accel2 * dt, -max_speed2, max_speed2);
    theta2 = theta2 + theta2_dot * dt;
  }
  theta1 = std::clamp(theta1, -pi, pi);
  theta2 = std::clamp(theta2, -pi, pi);
  state_ = {theta1, theta2, theta1_dot, theta2_dot};
  StepResult result;
  result.observation.assign(state_.begin(), state_.end());
  const double y1 = -std::cos(theta1);
  const double y2 = y1 - std::cos(theta2);
  result.terminated = y2 >= 1.0;
  result.reward = result.terminated ? 1000.0 : -10.0;
  return result;
}

}  // namespace ethoarena::friq
