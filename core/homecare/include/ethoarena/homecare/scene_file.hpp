#pragma once
/// @file
/// The home-care scene file (scenes/homecare/apartment.home): one statement per line, `#` comments,
/// lengths in metres, clock times hh:mm. docs/homecare.md gives the grammar; every error names
/// file:line and what was expected. Bounded: at most kMaxSceneBytes of text and kMaxStatements
/// statements; every number finite and inside the plan (or its own stated range).

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

#include "ethoarena/homecare/apartment.hpp"
#include "ethoarena/homecare/routine.hpp"

namespace ethoarena::homecare {

inline constexpr std::uintmax_t kMaxSceneBytes = 256 * 1024;
inline constexpr int kMaxStatements = 4000;

struct Scene {
  std::string file;
  Apartment apartment;
  Routine routine;
};

/// Parses and validates a scene (places named by routine, caregiver, dock and patrol exist; rooms,
/// beacons and zones inside the plan). Throws ethoarena::Error (kParse / kValidation) with
/// file:line.
[[nodiscard]] Scene parse_scene(std::string_view text, const std::string& file);
/// Reads `file` (at most kMaxSceneBytes) and parses it.
[[nodiscard]] Scene load_scene(const std::filesystem::path& file);

/// "hh:mm" (00:00 … 24:00) → seconds after midnight; nullopt when malformed.
[[nodiscard]] std::optional<double> parse_clock(std::string_view text);

}  // namespace ethoarena::homecare
