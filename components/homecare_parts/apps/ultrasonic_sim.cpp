// ethoarena-ultrasonic-sim: ceiling beacons: range frames over UDP
#include "ethoarena/homecare_parts/ultrasonic_sim_part.hpp"

int main(int argc, char** argv) {
  ethoarena::homecare_parts::UltrasonicSimPart part;
  return ethoarena::runtime::run_component(
      part, argc, argv,
      {.name = "ultrasonic_sim",
       .description = "ethoarena-ultrasonic-sim: ceiling beacons: range frames over UDP"});
}
