#pragma once
/// @file
/// Incidents the resident can have (what the monitoring system exists for) and the script that
/// says when they happen: from the command line (`fall@2:14:30`) or a scripted plan (one incident
/// a day, the kinds in turn, at seeded times). docs/homecare.md, "Adding an incident type".

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace ethoarena::homecare {

enum class IncidentKind {
  kFall,      ///< falls to the floor where they are and lies still until helped
  kWander,    ///< walks into a forbidden zone (the front door, the stove) while it is forbidden
  kInactive,  ///< stands still for a long time at a place where nobody normally stays
};
inline constexpr int kIncidentKinds = 3;
[[nodiscard]] const char* to_string(IncidentKind k) noexcept;
[[nodiscard]] std::optional<IncidentKind> parse_incident_kind(std::string_view s);

struct IncidentSpec {
  IncidentKind kind = IncidentKind::kFall;
  double time = 0;      ///< simulation time it begins [s] (day 1 starts at 0 = midnight)
  std::string target;   ///< kWander: the zone (empty: the first zone); otherwise unused
  double duration = 0;  ///< kWander: stay in the zone; kInactive: stand still [s]; 0 = default
};

/// `KIND@DAY:HH:MM[:SS][/TARGET]`, e.g. `fall@2:14:30`, `wander@3:02:10/front_door`. Throws
/// ethoarena::Error (kUsage) naming what was expected.
[[nodiscard]] IncidentSpec parse_incident(std::string_view text);

/// The scripted plan: one incident per day d = 1…days, kinds in turn (fall, wander, inactive),
/// a fall between 08:00 and 20:00, a wander between 23:00 and 04:00 (alternating zones), an
/// inactivity between 09:00 and 18:00; times drawn from the seed.
[[nodiscard]] std::vector<IncidentSpec> scripted_incidents(int days, std::uint64_t seed,
                                                           const std::vector<std::string>& zones);

}  // namespace ethoarena::homecare
