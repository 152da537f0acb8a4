#include "ethoarena/homecare/incident.hpp"

#include <fmt/format.h>

#include <charconv>

#include "ethoarena/common/error.hpp"
#include "ethoarena/common/printable.hpp"
#include "ethoarena/common/random.hpp"
#include "ethoarena/homecare/geometry.hpp"

namespace ethoarena::homecare {

const char* to_string(IncidentKind k) noexcept {
  switch (k) {
    case IncidentKind::kFall:
      return "fall";
    case IncidentKind::kWander:
      return "wander";
    case IncidentKind::kInactive:
      return "inactive";
  }
  return "?";
}

std::optional<IncidentKind> parse_incident_kind(std::string_view s) {
  for (int i = 0; i < kIncidentKinds; ++i) {
    const auto k = static_cast<IncidentKind>(i);
    if (s == to_string(k)) return k;
  }
  return std::nullopt;
}

IncidentSpec parse_incident(std::string_view text) {
  const auto fail = [&] {
    return Error(ErrorCategory::kUsage,
                 fmt::format("bad incident '{}' (expected KIND@DAY:HH:MM[:SS][/TARGET], KIND one "
                             "of fall, wander, inactive, e.g. fall@2:14:30)",
                             printable(text)));
  };
  const auto at = text.find('@');
  if (at == std::string_view::npos) throw fail();
  IncidentSpec spec;
  const auto kind = parse_incident_kind(text.substr(0, at));
  if (!kind) throw fail();
  spec.kind = *kind;
  std::string_view rest = text.substr(at + 1);
  if (const auto slash = rest.find('/'); slash != std::string_view::npos) {
    spec.target = std::string(rest.substr(slash + 1));
    rest = rest.substr(0, slash);
    if (spec.target.empty() || spec.target.size() > 40) throw fail();
  }
  int parts[4] = {0, 0, 0, 0};
  int n = 0;
  while (!rest.empty()) {
    if (n == 4) throw fail();
    const auto colon = rest.find(':');
    const auto field = rest.substr(0, colon);
    const auto [p, ec] = std::from_chars(field.data(), field.data() + field.size(), parts[n]);
    if (ec != std::errc() || p != field.data() + field.size() || field.empty()) throw fail();
    ++n;
    rest = colon == std::string_view::npos ? std::string_view{} : rest.substr(colon + 1);
    if (colon != std::string_view::npos && rest.empty()) throw fail();
  }
  if (n < 3) throw fail();
  if (parts[0] < 1 || parts[0] > 3650 || parts[1] < 0 || parts[1] > 23 || parts[2] < 0 ||
      parts[2] > 59 || parts[3] < 0 || parts[3] > 59)
    throw fail();
  spec.time = (parts[0] - 1) * kDay + parts[1] * 3600.0 + parts[2] * 60.0 + parts[3];
  return spec;
}

std::vector<IncidentSpec> scripted_incidents(int days, std::uint64_t seed,
                                             const std::vector<std::string>& zones) {
  Random rng(derive_seed(seed, 101));
  std::vector<IncidentSpec> out;
  int wanders = 0;
  for (int d = 0; d < days; ++d) {
    IncidentSpec s;
    s.kind = static_cast<IncidentKind>(d % kIncidentKinds);
    const double day = d * kDay;
    switch (s.kind) {
      case IncidentKind::kFall:
        s.time = day + rng.uniform(8, 20) * 3600;
        break;
      case IncidentKind::kWander:
        // 23:00 of this day … 04:00 of the next (kept inside the run).
        s.time = day + rng.uniform(23, 28) * 3600;
        if (s.time > days * kDay - 3600) s.time = day + rng.uniform(0.5, 4) * 3600;
        if (!zones.empty()) s.target = zones[static_cast<std::size_t>(wanders++) % zones.size()];
        break;
      case IncidentKind::kInactive:
        s.time = day + rng.uniform(9, 18) * 3600;
        break;
    }
    out.push_back(std::move(s));
  }
  return out;
}

}  // namespace ethoarena::homecare
