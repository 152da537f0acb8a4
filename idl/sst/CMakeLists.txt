# DDS types of the distributed Strange Situation Test (arena, dog brain, cyberdevices, observer).
ethoarena_idl_library(ethoarena_idl_sst sst.idl)
