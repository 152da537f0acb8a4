// ethoarena-pioneer-bridge: drive and alert-device commands to the Pioneer over UDP
#include "ethoarena/homecare_parts/pioneer_bridge_part.hpp"

int main(int argc, char** argv) {
  ethoarena::homecare_parts::PioneerBridgePart part;
  return ethoarena::runtime::run_component(
      part, argc, argv,
      {.name = "pioneer_bridge",
       .description =
           "ethoarena-pioneer-bridge: drive and alert-device commands to the Pioneer over UDP"});
}
