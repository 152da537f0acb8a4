// ethoarena-robot-bridge --udp ADDR:PORT [--bind ADDR[:PORT]] | --serial /dev/ttyX [--baud N]
//   [runtime options]
#include "ethoarena/ispace_io/args.hpp"
#include "ethoarena/robot_bridge/robot_bridge.hpp"

int main(int argc, char** argv) {
  auto args = ethoarena::ispace_io::rewrite_device_flags(
      argc, argv,
      {{"--udp", "udp"}, {"--bind", "bind"}, {"--serial", "serial"}, {"--baud", "baud"}});
  auto args_v = ethoarena::ispace_io::to_argv(args);
  ethoarena::robot_bridge::RobotBridge bridge;
  return ethoarena::runtime::run_component(
      bridge, static_cast<int>(args.size()), args_v.data(),
      {.name = "robot_bridge",
       .description = "Intelligent Space: dog commands -> robot",
       .rate_hz = 20});
}
