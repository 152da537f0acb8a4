# DDS types of the component runtime (heartbeat, clock, demo). idlc generates C; it is compiled as C.
if(ETHOARENA_CORE_ONLY)
  return()
endif()
idlc_generate(TARGET ethoarena_idl_runtime FILES runtime.idl WARNINGS no-implicit-extensibility)
