#include "ethoarena/homecare_parts/run_parameters.hpp"

#include <sstream>

#include "ethoarena/homecare/incident.hpp"

namespace ethoarena::homecare_parts {
std::vector<std::string> comma_list(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ','))
    if (!item.empty()) out.push_back(item);
  return out;
}

void declare_run_parameters(runtime::Parameters& p) {
  p.declare("seed", 1, "random seed (as `ethoarena homecare run --seed`)");
  p.declare("days", 1, "simulated days");
  p.declare("duration", 0.0, "simulated seconds (0: the whole days)");
  p.declare("scene", "", "scene file (default: scenes/homecare/apartment.home)");
  p.declare("model", "", "robot model file (default: scenes/homecare/robot.model)");
  p.declare("incidents", "", "extra incidents, comma-separated KIND@DAY:HH:MM[:SS][/ZONE]");
  p.declare("scripted", true, "add the scripted plan (one incident a day)");
  p.declare("fail_beacons", "", "beacon ids that are silent, comma-separated");
  p.declare("timeline_day", 1, "the day of timeline.csv and dayN.svg");
  p.declare("outliers", -1.0, "share of multipath outlier ranges (-1: the default 0.05)");
}

homecare::RunOptions run_options(const runtime::Parameters& p) {
  homecare::RunOptions o;
  o.seed = static_cast<std::uint64_t>(p.get_int("seed"));
  o.days = static_cast<int>(p.get_int("days"));
  o.duration_s = p.get_double("duration");
  o.scene_file = p.get_string("scene");
  o.model_file = p.get_string("model");
  for (const auto& s : comma_list(p.get_string("incidents")))
    o.incidents.push_back(homecare::parse_incident(s));
  o.scripted = p.get_bool("scripted");
  o.trace_day = static_cast<int>(p.get_int("timeline_day"));
  o.ultrasonic.failed = comma_list(p.get_string("fail_beacons"));
  if (const double outliers = p.get_double("outliers"); outliers >= 0) {
    if (outliers > 0.5) throw Error(ErrorCategory::kUsage, "outliers must be in [0, 0.5]");
    o.ultrasonic.outlier = outliers;
  }
  return homecare::checked_options(std::move(o));
}

}  // namespace ethoarena::homecare_parts
