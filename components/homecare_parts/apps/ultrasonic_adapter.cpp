// ethoarena-ultrasonic-adapter: UDP range frames to 3-D tag positions
#include "ethoarena/homecare_parts/ultrasonic_adapter_part.hpp"

int main(int argc, char** argv) {
  ethoarena::homecare_parts::UltrasonicAdapterPart part;
  return ethoarena::runtime::run_component(
      part, argc, argv,
      {.name = "ultrasonic_adapter",
       .description = "ethoarena-ultrasonic-adapter: UDP range frames to 3-D tag positions",
       .rate_hz = 10.0});
}
