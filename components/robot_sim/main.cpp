// ethoarena-robot-sim --pty LINK | --udp ADDR:PORT [runtime options]
#include "ethoarena/ispace_io/args.hpp"
#include "ethoarena/robot_sim/robot_sim.hpp"

int main(int argc, char** argv) {
  auto args =
      ethoarena::ispace_io::rewrite_device_flags(argc, argv, {{"--pty", "pty"}, {"--udp", "udp"}});
  auto args_v = ethoarena::ispace_io::to_argv(args);
  ethoarena::robot_sim::RobotSim sim;
  return ethoarena::runtime::run_component(
      sim, static_cast<int>(args.size()), args_v.data(),
      {.name = "robot_sim",
       .description = "Intelligent Space: simulated holonomic robot with gripper",
       .rate_hz = 100});
}
