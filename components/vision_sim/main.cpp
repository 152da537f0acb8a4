// ethoarena-vision-sim --send-to ADDR:PORT --map FILE [runtime options]
#include "ethoarena/ispace_io/args.hpp"
#include "ethoarena/vision_sim/vision_sim.hpp"

int main(int argc, char** argv) {
  auto args = ethoarena::ispace_io::rewrite_device_flags(
      argc, argv, {{"--send-to", "send_to"}, {"--map", "map"}});
  auto args_v = ethoarena::ispace_io::to_argv(args);
  ethoarena::vision_sim::VisionSim sim;
  return ethoarena::runtime::run_component(
      sim, static_cast<int>(args.size()), args_v.data(),
      {.name = "vision_sim",
       .description = "Intelligent Space: simulated positioning system (UDP)",
       .rate_hz = 30});
}
