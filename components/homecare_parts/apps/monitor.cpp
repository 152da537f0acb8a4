// ethoarena-homecare-monitor: the home-care run's lock-step clock, records and report
#include "ethoarena/homecare_parts/monitor_part.hpp"

int main(int argc, char** argv) {
  ethoarena::homecare_parts::MonitorPart part;
  return ethoarena::runtime::run_component(
      part, argc, argv,
      {.name = "monitor",
       .description =
           "ethoarena-homecare-monitor: the home-care run's lock-step clock, records and report",
       .rate_hz = 1000.0});
}
