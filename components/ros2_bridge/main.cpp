// ethoarena-ros2-bridge: the arena's topics under ROS 2's names and message shapes
// (docs/interop.md).
#include "ethoarena/ros2_bridge/ros2_bridge_component.hpp"

int main(int argc, char** argv) {
  ethoarena::ros2_bridge::Ros2BridgeComponent bridge;
  return ethoarena::runtime::run_component(
      bridge, argc, argv,
      {.name = "ros2_bridge",
       .description = "ethoarena-ros2-bridge: the arena for ROS 2 tools (rt/ethoarena/..., /tf, "
                      "/clock) and ROS 2 operator commands for the cyberdevices"});
}
