#include "ethoarena/wire/calibration.hpp"

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <complex>
#include <numbers>
#include <optional>
#include <vector>

#include "ethoarena/common/error.hpp"
#include "ethoarena/common/staged_output.hpp"
#include "yaml_document.hpp"

namespace ethoarena::wire {
namespace {

using Complex = std::complex<double>;

[[noreturn]] void fail(const std::string& name, const YAML::Node& at, const std::string& what) {
  const YAML::Mark m = at.Mark();
  throw Error(ErrorCategory::kValidation,
              SourceLocation{name, m.line >= 0 ? m.line + 1 : 0, m.column >= 0 ? m.column + 1 : 0},
              what);
}

double number(const std::string& name, const YAML::Node& n, const char* what) {
  double v = 0.0;
  try {
    if (!n.IsScalar()) fail(name, n, fmt::format("{} must be a number", what));
    v = n.as<double>();
  } catch (const YAML::Exception&) {
    fail(name, n, fmt::format("{} must be a number, got '{}'", what, n.Scalar()));
  }
  if (!std::isfinite(v)) fail(name, n, fmt::format("{} must be finite", what));
  return v;
}

std::pair<double, double> point(const std::string& name, const YAML::Node& n, const char* what) {
  if (!n || !n.IsSequence() || n.size() != 2) {
    fail(name, n ? n : YAML::Node{}, fmt::format("{} must be a point [x, y] in metres", what));
  }
  return {number(name, n[0], what), number(name, n[1], what)};
}

}  // namespace

Calibration::Calibration(double rotation_rad, double scale, double tx, double ty)
    : rotation_(rotation_rad), scale_(scale), tx_(tx), ty_(ty) {
  if (!std::isfinite(rotation_rad) || !std::isfinite(tx) || !std::isfinite(ty)) {
    throw Error(ErrorCategory::kValidation, "calibration: rotation and translation must be finite");
  }
  if (!(scale >= kMinScale && scale <= kMaxScale)) {
    throw Error(ErrorCategory::kValidation,
                fmt::format("calibration: scale must be in [{:g}, {:g}], got {}", kMinScale,
                            kMaxScale, scale));
  }
  if (std::abs(tx) > kMaxTranslation || std::abs(ty) > kMaxTranslation) {
    throw Error(ErrorCategory::kValidation,
                fmt::format("calibration: translation must be within ±{:g} m", kMaxTranslation));
  }
}

Calibration Calibration::fit(std::span<const PointPair> pairs) {
  if (pairs.size() < 2) {
    throw Error(ErrorCategory::kValidation,
                "calibration: a fit needs at least 2 point pairs (3 or more to see its residual)");
  }
  if (pairs.size() > kMaxPairs) {
    throw Error(ErrorCategory::kValidation,
                fmt::format("calibration: at most {} point pairs", kMaxPairs));
  }
  // Points of the plane as complex numbers: the similarity is w = a·z + b with a = s·e^{iθ}.
  Complex z_mean{};
  Complex w_mean{};
  for (const PointPair& p : pairs) {
    z_mean += Complex{p.vision_x, p.vision_y};
    w_mean += Complex{p.room_x, p.room_y};
  }
  const double n = static_cast<double>(pairs.size());
  z_mean /= n;
  w_mean /= n;
  Complex num{};
  double den = 0.0;
  for (const PointPair& p : pairs) {
    const Complex dz = Complex{p.vision_x, p.vision_y} - z_mean;
    const Complex dw = Complex{p.room_x, p.room_y} - w_mean;
    num += dw * std::conj(dz);
    den += std::norm(dz);
  }
  if (!(den > 1e-12) || !std::isfinite(den)) {
    throw Error(ErrorCategory::kValidation,
                "calibration: the vision points of the pairs coincide, they fix no rotation");
  }
  const Complex a = num / den;
  if (!(std::abs(a) > 1e-9)) {
    throw Error(ErrorCategory::kValidation,
                "calibration: the room points of the pairs coincide (or only a mirror image maps "
                "the vision points onto them)");
  }
  const Complex b = w_mean - a * z_mean;
  Calibration c(std::arg(a), std::abs(a), b.real(), b.imag());
  double sum = 0.0;
  for (const PointPair& p : pairs) {
    sum += std::norm(a * Complex{p.vision_x, p.vision_y} + b - Complex{p.room_x, p.room_y});
  }
  c.residual_ = std::sqrt(sum / n);
  return c;
}

Calibration Calibration::load(const std::filesystem::path& file) {
  return parse(read_file(file, kMaxFileBytes), file.string());
}

Calibration Calibration::parse(const std::string& yaml, const std::string& name) {
  const YAML::Node root = detail::load_yaml_document(yaml, name);
  if (!root.IsMap()) {
    throw Error(ErrorCategory::kValidation, SourceLocation{name, 1, 1},
                "expected a map with rotation_deg/translation/scale, or with pairs");
  }
  std::optional<double> max_residual;
  bool direct = false;
  for (const auto& entry : root) {
    const std::string key = entry.first.IsScalar() ? entry.first.Scalar() : std::string{};
    if (key == "rotation_deg" || key == "translation" || key == "scale") {
      direct = true;
    } else if (key == "max_residual") {
      max_residual = number(name, entry.second, "max_residual");
      if (!(*max_residual > 0.0)) fail(name, entry.second, "max_residual must be positive");
    } else if (key != "pairs") {
      fail(name, entry.first,
           fmt::format("unknown key '{}' (allowed: rotation_deg, translation, scale, pairs, "
                       "max_residual)",
                       key));
    }
  }
  const YAML::Node pairs = root["pairs"];
  if (direct && pairs) fail(name, pairs, "give either rotation_deg/translation/scale or pairs");
  if (pairs) {
    if (!pairs.IsSequence())
      fail(name, pairs, "pairs must be a list of {vision: [x, y], room: [x, y]}");
    if (pairs.size() > kMaxPairs) fail(name, pairs, fmt::format("at most {} pairs", kMaxPairs));
    std::vector<PointPair> measured;
    for (const auto& p : pairs) {
      if (!p.IsMap() || p.size() != 2 || !p["vision"] || !p["room"]) {
        fail(name, p, "each pair is {vision: [x, y], room: [x, y]}");
      }
      const auto [vx, vy] = point(name, p["vision"], "vision");
      const auto [rx, ry] = point(name, p["room"], "room");
      measured.push_back({vx, vy, rx, ry});
    }
    Calibration c;
    try {
      c = fit(measured);
    } catch (const Error& e) {  // also a fitted scale or shift outside the bounds
      fail(name, pairs, e.detail());
    }
    const double limit = max_residual.value_or(0.05);
    if (c.residual_rms() > limit) {
      fail(name, pairs,
           fmt::format("the pairs fit no rotation + scale + shift: RMS residual {:.3f} m exceeds "
                       "max_residual {:.3f} m (a mislabelled pair, or a mirrored axis?)",
                       c.residual_rms(), limit));
    }
    return c;
  }
  if (max_residual) fail(name, root["max_residual"], "max_residual belongs to a fit from pairs");
  double rotation_deg = 0.0;
  double scale = 1.0;
  std::pair<double, double> t{0.0, 0.0};
  if (const auto r = root["rotation_deg"]) rotation_deg = number(name, r, "rotation_deg");
  if (const auto s = root["scale"]) {
    scale = number(name, s, "scale");
    if (!(scale >= kMinScale && scale <= kMaxScale)) {
      fail(name, s, fmt::format("scale must be in [{:g}, {:g}]", kMinScale, kMaxScale));
    }
  }
  if (const auto tr = root["translation"]) {
    t = point(name, tr, "translation");
    if (std::abs(t.first) > kMaxTranslation || std::abs(t.second) > kMaxTranslation) {
      fail(name, tr, fmt::format("translation must be within ±{:g} m", kMaxTranslation));
    }
  }
  return {std::remainder(rotation_deg, 360.0) * std::numbers::pi / 180.0, scale, t.first, t.second};
}

Pose2 Calibration::apply(const Pose2& vision) const noexcept {
  const double c = std::cos(rotation_) * scale_;
  const double s = std::sin(rotation_) * scale_;
  Pose2 out;
  out.x = c * vision.x - s * vision.y + tx_;
  out.y = s * vision.x + c * vision.y + ty_;
  out.heading = std::remainder(vision.heading + rotation_, 2.0 * std::numbers::pi);
  return out;
}

std::string Calibration::str() const {
  std::string s = fmt::format("θ={:.3f}° s={:.4f} t=({:.3f}, {:.3f}) m",
                              rotation_ * 180.0 / std::numbers::pi, scale_, tx_, ty_);
  if (residual_ > 0.0) s += fmt::format(", residual {:.4f} m", residual_);
  return s;
}

}  // namespace ethoarena::wire
