# DDS types of the home-care monitoring system (alerts, acknowledgements, tag fixes, robot state).
ethoarena_idl_library(ethoarena_idl_homecare homecare.idl)
