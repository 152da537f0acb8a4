#pragma once
/// @file
/// The concrete environments (docs/friq.md):
/// - CartPoleFriq: the Barto-Sutton-Anderson cart-pole of J. A. Martin H.'s demo and FRIQ-learning,
///   21 graded forces, the shaped reward on the next state (signed theta-dot quirk kept), failure
///   at |x| > 4 m or |theta| > 45 degrees;
/// - CartPoleV1: Gymnasium's CartPole-v1 dynamics, termination and reward (+-10 N, 2.4 m / 12 deg,
///   +1 per step; wrap it in TimeLimit(500));
/// - MountainCar: the FRIQ/Martin mountain car (-10 per step, +1000 at the goal);
/// - Acrobot: the FRIQ/Martin acrobot (-10 per step, +1000 when the tip reaches height +1).

#include <array>
#include <random>

#include "ethoarena/friq/environment.hpp"

namespace ethoarena::friq {

class CartPoleFriq final : public Environment {
 public:
  /// `start`: FRIQ's [1, 0, 0, 0] by default; Martin's discrete demo starts at [0, 0, 0, 0.01].
  explicit CartPoleFriq(std::array<double, 4> start = {1.0, 0.0, 0.0, 0.0});

  [[nodiscard]] std::string name() const override { return "cartpole"; }
  [[nodiscard]] std::size_t observation_size() const override { return 4; }
  [[nodiscard]] const std::vector<double>& actions() const override { return actions_; }
  Observation reset(std::optional<std::uint64_t> seed = std::nullopt) override;
  StepResult step(std::size_t action) override;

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

  [[nodiscard]] std::string name() const override { return "cartpole-v1"; }
  [[nodiscard]] std::size_t observation_size() const override { return 4; }
  [[nodiscard]] const std::vector<double>& actions() const override { return actions_; }
  /// Start state uniform in [-0.05, 0.05)^4 from a seeded mt19937_64 (the dynamics are Gymnasium's,
  /// the random stream is not numpy's PCG64).
  Observation reset(std::optional<std::uint64_t> seed = std::nullopt) override;
  StepResult step(std::size_t action) override;

 private:
  std::array<double, 4> state_{};
  std::mt19937_64 rng_{0};
  bool terminated_ = false;
  bool steps_beyond_terminated_ = false;
  std::vector<double> actions_{0.0, 1.0};
};

class MountainCar final : public Environment {
 public:
  MountainCar();

  [[nodiscard]] std::string name() const override { return "mountaincar"; }
  [[nodiscard]] std::size_t observation_size() const override { return 2; }
  [[nodiscard]] const std::vector<double>& actions() const override { return actions_; }
  Observation reset(std::optional<std::uint64_t> seed = std::nullopt) override;
  StepResult step(std::size_t action) override;

 private:
  std::array<double, 2> state_{};
  std::vector<double> actions_{-1.0, 0.0, 1.0};
};

class Acrobot final : public Environment {
 public:
  Acrobot();

  [[nodiscard]] std::string name() const override { return "acrobot"; }
  [[nodiscard]] std::size_t observation_size() const override { return 4; }
  [[nodiscard]] const std::vector<double>& actions() const override { return actions_; }
  Observation reset(std::optional<std::uint64_t> seed = std::nullopt) override;
  StepResult step(std::size_t action) override;

 private:
  std::array<double, 4> state_{};
  std::vector<double> actions_{-1.0, 0.0, 1.0};
};

}  // namespace ethoarena::friq
