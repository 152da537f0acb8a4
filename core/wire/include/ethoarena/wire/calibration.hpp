#pragma once
/// @file
/// Calibration of a positioning system: the transform from its own frame (where its cameras or
/// beacons say a tag is) into the room's plan frame (the frame of sst::Room, metres, origin at the
/// room's lower-left inner corner).
///
/// The transform is a plane similarity, p_room = s·R(θ)·p_vision + t, and a heading turns by θ.
/// A lab gives it either directly or as measured point pairs, from which the least-squares
/// similarity is fitted (docs/ispace.md, "Calibration", explains the fit). Mirror images are not
/// transforms a positioning system produces, so they are not representable: a set of pairs that
/// only a reflection explains fits badly and is refused by its residual.
///
/// File format (YAML), either
///
///     rotation_deg: 90          # θ, counter-clockwise, default 0
///     translation: [6.0, 0.0]   # t in metres, default [0, 0]
///     scale: 1.0                # s > 0, default 1
///
/// or
///
///     pairs:                    # 2 to 64 pairs, not all at one point
///       - {vision: [0.0, 0.0], room: [6.0, 0.0]}
///       - {vision: [1.0, 0.0], room: [6.0, 1.0]}
///     max_residual: 0.05        # refuse a fit whose RMS residual exceeds this [m], default 0.05
///
/// The two forms do not mix. Errors name the file and line (ethoarena::Error, kParse/kValidation).

#include <cstddef>
#include <filesystem>
#include <span>
#include <string>

#include "ethoarena/wire/messages.hpp"

namespace ethoarena::wire {

/// One measured correspondence: where the positioning system saw a tag, where it really was.
struct PointPair {
  double vision_x = 0.0;
  double vision_y = 0.0;
  double room_x = 0.0;
  double room_y = 0.0;
};

class Calibration {
 public:
  /// The identity (a positioning system already calibrated to the room).
  Calibration() = default;
  /// θ [rad], s in [kMinScale, kMaxScale] and t [m] within ±kMaxTranslation. Throws
  /// ethoarena::Error (kValidation) otherwise.
  Calibration(double rotation_rad, double scale, double tx, double ty);

  /// Least-squares similarity through the pairs (at least 2, not all at one vision point).
  /// Throws ethoarena::Error (kValidation) when they do not determine one.
  [[nodiscard]] static Calibration fit(std::span<const PointPair> pairs);

  [[nodiscard]] static Calibration load(const std::filesystem::path& file);
  [[nodiscard]] static Calibration parse(const std::string& yaml,
                                         const std::string& name = "<string>");

  [[nodiscard]] Pose2 apply(const Pose2& vision) const noexcept;

  [[nodiscard]] double rotation_rad() const noexcept { return rotation_; }
  [[nodiscard]] double scale() const noexcept { return scale_; }
  [[nodiscard]] double tx() const noexcept { return tx_; }
  [[nodiscard]] double ty() const noexcept { return ty_; }
  /// RMS distance between the fitted room points and the measured ones [m]; 0 when given directly.
  [[nodiscard]] double residual_rms() const noexcept { return residual_; }
  [[nodiscard]] bool is_identity() const noexcept {
    return rotation_ == 0.0 && scale_ == 1.0 && tx_ == 0.0 && ty_ == 0.0;
  }
  /// "θ=90.000° s=1.0000 t=(6.000, 0.000) m[, residual 0.003 m]" for logs.
  [[nodiscard]] std::string str() const;

  static constexpr std::size_t kMaxPairs = 64;
  static constexpr double kMinScale = 1e-6;       ///< a positioning system in micrometres
  static constexpr double kMaxScale = 1e6;        ///< … or in megametres
  static constexpr double kMaxTranslation = 1e6;  ///< metres
  static constexpr std::uintmax_t kMaxFileBytes = 64 * 1024;

 private:
  double rotation_ = 0.0;
  double scale_ = 1.0;
  double tx_ = 0.0;
  double ty_ = 0.0;
  double residual_ = 0.0;
};

}  // namespace ethoarena::wire
