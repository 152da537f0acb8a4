// Any text given as a positioning system's tag map or calibration file: it parses or fails with
// ethoarena::Error (never another exception, a crash or unbounded work), and a calibration that
// parses maps every finite pose of a room-sized area to a finite pose.
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "ethoarena/common/error.hpp"
#include "ethoarena/wire/calibration.hpp"
#include "ethoarena/wire/vision_intake.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace ethoarena;
  if (size > wire::Calibration::kMaxFileBytes) return 0;  // the loaders refuse larger files
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    (void)wire::TagMap::parse(text, "map.yaml");
  } catch (const Error&) {
  }
  try {
    const wire::Calibration c = wire::Calibration::parse(text, "cal.yaml");
    const wire::Pose2 p = c.apply({.x = 1e3, .y = -1e3, .heading = 3.0});
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.heading)) std::abort();
  } catch (const Error&) {
  }
  return 0;
}
