// An operator's incident command (ethoarena/homecare/incident_command) as the resident takes it:
// the script's spec at the step's time, or an Error(kValidation) saying what is wrong.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "ethoarena/common/error.hpp"
#include "ethoarena/homecare/monitoring_run.hpp"
#include "ethoarena/homecare_dds/convert.hpp"

namespace ethoarena::homecare_dds {
namespace {

const homecare::Apartment& apartment() {
  static const homecare::Scene scene =
      homecare::load_scene(homecare::checked_options({}).scene_file);
  return scene.apartment;
}

std::string rejection(const IncidentCommand& c) {
  try {
    (void)incident_from_command(c, apartment(), 10);
  } catch (const Error& e) {
    EXPECT_EQ(e.category(), ErrorCategory::kValidation);
    return e.detail();
  }
  ADD_FAILURE() << "accepted";
  return {};
}

TEST(IncidentCommand, BecomesTheScriptsSpecNow) {
  const auto c = incident_command(homecare::IncidentKind::kWander, "stove", 90, "alice", 7);
  const homecare::IncidentSpec s = incident_from_command(c, apartment(), 123.4);
  EXPECT_EQ(s.kind, homecare::IncidentKind::kWander);
  EXPECT_EQ(s.time, 123.4);
  EXPECT_EQ(s.target, "stove");
  EXPECT_EQ(s.duration, 90);
  EXPECT_EQ(incident_from_command(incident_command(homecare::IncidentKind::kFall, "", 0, "cli", 1),
                                  apartment(), 0)
                .kind,
            homecare::IncidentKind::kFall);
}

TEST(IncidentCommand, BadOnesAreRejectedSayingWhy) {
  auto c = incident_command(homecare::IncidentKind::kFall, "", 0, "mallory", 3);
  c.kind = 7;
  EXPECT_NE(rejection(c).find("unknown kind 7"), std::string::npos);
  EXPECT_NE(rejection(c).find("from 'mallory'"), std::string::npos);
  EXPECT_NE(rejection(incident_command(homecare::IncidentKind::kWander, "nowhere", 0, "x", 1))
                .find("no forbidden zone 'nowhere' (zones: front_door, stove)"),
            std::string::npos);
  EXPECT_NE(rejection(incident_command(homecare::IncidentKind::kFall, "stove", 0, "x", 1))
                .find("a fall has no target"),
            std::string::npos);
  for (const double d : {-1.0, kMaxIncidentDuration + 1, std::numeric_limits<double>::quiet_NaN()})
    EXPECT_NE(rejection(incident_command(homecare::IncidentKind::kInactive, "", d, "x", 1))
                  .find("duration"),
              std::string::npos)
        << d;
}

}  // namespace
}  // namespace ethoarena::homecare_dds
