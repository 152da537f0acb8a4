# ethoarena_msgs: a ROS 2 interface package (colcon build in a ROS 2 workspace). Not part of the
# ethoarena build: idl/CMakeLists.txt does not add this folder.
cmake_minimum_required(VERSION 3.8)
project(ethoarena_msgs)
find_package(ament_cmake REQUIRED)
find_package(rosidl_default_generators REQUIRED)
rosidl_generate_interfaces(${PROJECT_NAME}
  msg/NamedValue.msg
  msg/DogState.msg
  msg/DogInfo.msg
  msg/ObserverEvent.msg
  msg/ObserverSummary.msg
  msg/OperatorCommand.msg
)
ament_package()
