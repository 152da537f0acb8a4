# Wire formats of the Intelligent Space devices (vision system, robot): protobuf-lite.
ethoarena_proto_library(ethoarena_idl_wire LITE vision.proto robot.proto ultrasonic.proto pioneer.proto)
