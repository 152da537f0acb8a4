# DDS types of the Intelligent Space (vision adapter statistics, robot status, tracked bodies).
ethoarena_idl_library(ethoarena_idl_ispace ispace.idl)
