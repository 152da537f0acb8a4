# DDS types of ROS 2 messages (standard ones and ethoarena_msgs), as ethoarena-ros2-bridge publishes them.
ethoarena_idl_library(ethoarena_idl_ros2 ros2_dds.idl)
