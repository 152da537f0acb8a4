<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<package format="3">
  <name>ethoarena_msgs</name>
  <version>1.0.0</version>
  <description>ethoarena's own ROS 2 messages (dog state and info, observer figures, operator
    commands); the field names and types follow ethoarena's DDS IDL (idl/sst/sst.idl), type
    version 1 (docs/interop.md).</description>
  <maintainer email="ethoarena@example.org">ethoarena</maintainer>
  <license>Apache-2.0</license>
  <buildtool_depend>ament_cmake</buildtool_depend>
  <buildtool_depend>rosidl_default_generators</buildtool_depend>
  <exec_depend>rosidl_default_runtime</exec_depend>
  <member_of_group>rosidl_interface_packages</member_of_group>
  <export>
    <build_type>ament_cmake</build_type>
  </export>
</package>
