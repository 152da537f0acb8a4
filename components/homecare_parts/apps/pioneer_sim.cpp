// ethoarena-pioneer-sim: a simulated Pioneer3-DX with the alert device, on UDP
#include "ethoarena/homecare_parts/pioneer_sim_part.hpp"

int main(int argc, char** argv) {
  ethoarena::homecare_parts::PioneerSimPart part;
  return ethoarena::runtime::run_component(
      part, argc, argv,
      {.name = "pioneer_sim",
       .description =
           "ethoarena-pioneer-sim: a simulated Pioneer3-DX with the alert device, on UDP",
       .rate_hz = 1000.0});
}
