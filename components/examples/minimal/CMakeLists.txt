# The minimal example: one IDL type, a publisher and a subscriber on the component runtime.
ethoarena_idl_library(hello_idl hello.idl)
foreach(side publisher subscriber)
  add_executable(hello-${side} ${side}.cpp)
  target_include_directories(hello-${side} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(hello-${side} PRIVATE hello_idl ethoarena_runtime fmt::fmt)
endforeach()
