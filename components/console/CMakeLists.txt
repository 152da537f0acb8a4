# ethoarena-console: the operator console (HTTP + WebSocket, Boost.Beast; TLS with OpenSSL) of a
# running SST. docs/console.md. The message protocol and the token file (ethoarena_console_protocol)
# need no DDS, so the core-only sanitizer/fuzz build builds them too.
add_library(ethoarena_console_protocol STATIC src/protocol.cpp src/access.cpp src/claims.cpp)
target_include_directories(ethoarena_console_protocol PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(ethoarena_console_protocol PUBLIC ethoarena_common ethoarena_homecare
  PRIVATE fmt::fmt nlohmann_json::nlohmann_json)
if(ETHOARENA_CORE_ONLY)
  return()
endif()

find_package(Boost 1.74 REQUIRED)   # Beast and Asio are header-only
find_package(OpenSSL REQUIRED)
add_library(ethoarena_console STATIC src/world_state.cpp src/homecare_scene.cpp src/http_server.cpp
  src/console_component.cpp)
target_include_directories(ethoarena_console PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(ethoarena_console
  PUBLIC ethoarena_console_protocol ethoarena_runtime ethoarena_interfaces ethoarena_sst nlohmann_json::nlohmann_json
  PRIVATE ethoarena_recording Boost::headers OpenSSL::SSL OpenSSL::Crypto Threads::Threads fmt::fmt)
# One TU per Beast server (heavy templates); the web root of the source tree as the last fallback.
target_compile_definitions(ethoarena_console PRIVATE
  ETHOARENA_CONSOLE_WEB_DIR="${CMAKE_CURRENT_SOURCE_DIR}/web" BOOST_BEAST_USE_STD_STRING_VIEW)
add_executable(ethoarena-console main.cpp)
target_link_libraries(ethoarena-console PRIVATE ethoarena_console)
