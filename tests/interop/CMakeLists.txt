# idl/ros2 (the ethoarena_msgs ROS 2 package) stays in step with idl/sst/sst.idl: pure parsing.
ethoarena_gtest(ros2_msgs_tests SOURCES ros2_msgs_test.cpp)
# The bridge's conversions to ROS 2 conventions (time stamps, heading as a quaternion).
ethoarena_gtest(ros2_bridge_tests SOURCES ros2_convert_test.cpp LIBS ethoarena_ros2_bridge)

# An independent DDS client written against eProsima Fast DDS only (Debian libfastrtps-dev 2.9): no
# generated code of ours, no Cyclone headers. It joins a distributed lock-step SST run as one more
# participant, checks every topic and commands a cyberdevice (docs/interop.md). Fast DDS is a
# dependency like any other (deploy/packages.txt): without it the configure step fails.
find_package(fastrtps REQUIRED)
find_package(fastcdr REQUIRED)

add_executable(interop_client interop_client.cpp)
set_target_properties(interop_client PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
target_link_libraries(interop_client PRIVATE fastrtps fastcdr)
target_compile_features(interop_client PRIVATE cxx_std_20)

# Domain 170 (unused by any other test).
add_test(NAME Interop.FastDdsClientJoinsALockstepRun
         COMMAND interop_client --domain 170 --timeout 90 --
                 $<TARGET_FILE:ethoarena> launch ${CMAKE_CURRENT_SOURCE_DIR}/sst_interop.yaml
                 --domain 170
                 --set scenario=${PROJECT_SOURCE_DIR}/scenes/sst/short.scenario
                 --set profile=${PROJECT_SOURCE_DIR}/scenes/sst/profiles/typical.profile
                 --set model=${PROJECT_SOURCE_DIR}/scenes/sst/dog.model
                 --set out=${CMAKE_CURRENT_BINARY_DIR}/sst_out)
set_tests_properties(Interop.FastDdsClientJoinsALockstepRun PROPERTIES LABELS "integration;interop"
                     TIMEOUT 120)
