#pragma once
/// @file
/// The concrete environments (docs/friq.md, "Environments"); each is registered under its id in
/// registry.hpp with its time limit and reward threshold:
/// - CartPoleFriq: the Barto-Sutton-Anderson cart-pole of J. A. Martin H.'s demo and FRIQ-learning,
///   21 graded forces, the shaped reward on the next state (signed theta-dot quirk kept), failure
///   at |x| > 4 m or |theta| > 45 degrees;
/// - CartPoleV1: Gymnasium's CartPole-v1 dynamics, termination and reward (+-10 N, 2.4 m / 12 deg,
///   +1 per step; registered with a 500-step TimeLimit);
/// - MountainCar: the FRIQ/Martin mountain car (-10 per step, +1000 at the goal);
/// - Acrobot: the FRIQ/Martin acrobot (-10 per step, +1000 when the tip reaches height +1).

#include <array>
#include <random>
#include <vector>

#include "ethoarena/friq/environment.hpp"

namespace ethoarena::friq {

class CartPoleFriq final : public Environment {
 public:
  /// `start`: FRIQ's [1, 0, 0, 0] by default; Martin's discrete demo starts at [0, 0, 0, 0.01].
  explicit CartPoleFriq(std::array<double, 4> start = {1.0, 0.0, 0.0, 0.0});

  /// Discrete(21): action i pushes with 10 * presets::cartpole_actions()[i] N (-10 ... 10 N).
  [[nodiscard]] Discrete action_space() const override;
  /// [-8, 8] m, velocities unbounded, [-pi/2, pi/2] rad: twice the failure thresholds, as
  /// Gymnasium's CartPole bounds its observations.
  [[nodiscard]] Box observation_space() const override;
  ResetResult reset(std::optional<std::uint64_t> seed = std::nullopt) override;
  StepResult step(std::int64_t action) override;

  /// One Euler step of the dynamics with force = 10 * action value (no reward, no checks).
  [[nodiscard]] static std::array<double, 4> dynamics(const std::array<double, 4>& s,
                                                      double action);

 private:
  std::array<double, 4> start_;
  std::array<double, 4> state_{};
  std::vector<double> actions_;
};

class CartPoleV1 final : public Environment {
 public:
  CartPoleV1();

  /// Discrete(2): 0 pushes left, 1 pushes right (10 N).
  [[nodiscard]] Discrete action_space() const override { return {2, 0}; }
  /// Gymnasium's float32 bounds: +-4.8 m, +-FLT_MAX, +-0.418879 rad (24 degrees), +-FLT_MAX.
  [[nodiscard]] Box observation_space() const override;
  /// Start state uniform in [-0.05, 0.05)^4 from a seeded mt19937_64 (the dynamics are Gymnasium's,
  /// the random stream is not numpy's PCG64).
  ResetResult reset(std::optional<std::uint64_t> seed = std::nullopt) override;
  StepResult step(std::int64_t action) override;

 private:
  std::array<double, 4> state_{};
  std::mt19937_64 rng_{0};
  bool terminated_ = false;
  bool steps_beyond_terminated_ = false;
};

class MountainCar final : public Environment {
 public:
  MountainCar();

  /// Discrete(3): 0 pushes left, 1 does nothing, 2 pushes right.
  [[nodiscard]] Discrete action_space() const override { return {3, 0}; }
  /// Position [-1.5, 0.6] (the car stops at -1.5; an episode ends at 0.45 with speed <= 0.07, so it
  /// never passes Gymnasium's 0.6), speed [-0.07, 0.07].
  [[nodiscard]] Box observation_space() const override;
  ResetResult reset(std::optional<std::uint64_t> seed = std::nullopt) override;
  StepResult step(std::int64_t action) override;

 private:
  std::array<double, 2> state_{};
  std::vector<double> actions_{-1.0, 0.0, 1.0};
};

class Acrobot final : public Environment {
 public:
  Acrobot();

  /// Discrete(3): torque -1, 0, +1 on the second joint.
  [[nodiscard]] Discrete action_space() const override { return {3, 0}; }
  /// Angles [-pi, pi], angular velocities [-4 pi, 4 pi] and [-9 pi, 9 pi] (the clamps of step()).
  [[nodiscard]] Box observation_space() const override;
  ResetResult reset(std::optional<std::uint64_t> seed = std::nullopt) override;
  StepResult step(std::int64_t action) override;

 private:
  std::array<double, 4> state_{};
  std::vector<double> actions_{-1.0, 0.0, 1.0};
};

}  // namespace ethoarena::friq
