#pragma once
/// @file
/// Behaviour fusion (dissertation 5.2, 5.4): movement components are merged by a weighted sum of
/// their movement vectors; parallel actions (tail, head, toy) by their own weighted averages.
/// Conflicts — components pulling towards different targets with similar weights — are resolved
/// per conflict group by sharpening the weights towards the strongest member before summing, so two
/// opposite pulls do not cancel into an indecisive standstill.

#include <Eigen/Core>
#include <cstddef>
#include <span>
#include <string>
#include <vector>

namespace ethoarena::automaton {

/// What one movement behaviour component wants: a direction scaled to the desired speed fraction
/// (|direction| ≤ 1; 0 = stay) and its weight (the automaton state that drives it).
struct MovementProposal {
  Eigen::Vector2d direction = Eigen::Vector2d::Zero();
  double weight = 0.0;
  int group = 0;  ///< components in the same group conflict; -1 = never conflicts
};

/// One proposal for a parallel actuator (tail rate, head yaw, …).
struct ParallelProposal {
  std::size_t actuator = 0;
  double value = 0.0;
  double weight = 0.0;
};

struct FusionSettings {
  double sharpness = 2.0;  ///< w ← w·(w / w_max_in_group)^sharpness; 0 disables conflict resolution
  double min_weight = 0.02;  ///< proposals below are ignored
  double max_speed = 1.0;    ///< |result| is clamped to this fraction
};

class Fusion {
 public:
  explicit Fusion(FusionSettings settings = {}) : settings_(settings) {}

  /// Σ wᵢ'·dᵢ / max(1, Σ wᵢ'), with wᵢ' the conflict-resolved weights. A lone weak component
  /// therefore moves slowly, and a "stay" proposal (direction 0) damps the others.
  [[nodiscard]] Eigen::Vector2d fuse_movement(std::span<const MovementProposal> proposals) const;
  /// Weighted mean per actuator; actuators nobody proposes keep `fallback`.
  [[nodiscard]] std::vector<double> fuse_parallel(std::span<const ParallelProposal> proposals,
                                                  std::span<const double> fallback) const;
  /// The conflict-resolved weights, in proposal order (for inspection and tests).
  [[nodiscard]] std::vector<double> resolved_weights(
      std::span<const MovementProposal> proposals) const;

  [[nodiscard]] const FusionSettings& settings() const noexcept { return settings_; }

 private:
  FusionSettings settings_;
};

}  // namespace ethoarena::automaton
