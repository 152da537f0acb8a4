# DDS types of ethoarena-ping / ethoarena-pong (latency tool, runtime integration tests).
ethoarena_idl_library(ethoarena_idl_demo demo.idl)
