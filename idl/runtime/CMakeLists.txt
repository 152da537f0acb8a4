# DDS types of the component runtime: heartbeat and lock-step clock.
ethoarena_idl_library(ethoarena_idl_runtime runtime.idl)
