# The recorder's file format: length-delimited protobuf records (see recording.proto).
ethoarena_proto_library(ethoarena_idl_recorder FULL recording.proto)
