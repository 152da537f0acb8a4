#pragma once
/// @file
/// A component that a distributed run lost for a while (killed, crashed, hung). A report of such a
/// run is *degraded*: from `from` on the lost part (a person's actions, the dog's decisions, …) is
/// missing or frozen, so its figures are not those of a complete test. report.json gets a
/// `degraded` section and report.txt a DEGRADED block (docs/safety.md); a complete run has neither.

#include <string>

namespace ethoarena::sst {

/// One instant of a run, on both clocks.
struct RunInstant {
  double sim_s = 0;      ///< simulated time [s]
  std::string wall_utc;  ///< wall-clock time, UTC ISO 8601 with milliseconds ("…T12:00:03.250Z")
};

struct ComponentLoss {
  std::string component;  ///< qualified name, e.g. "owner"
  std::string reason;     ///< e.g. "no heartbeat for 5.0 s (killed or hung)", "error: …"
  RunInstant from;        ///< its last sign of life
  RunInstant to;          ///< heard again (`back`), or the end of the run
  bool back = false;      ///< it came back before the end of the run
};

}  // namespace ethoarena::sst
