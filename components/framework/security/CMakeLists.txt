# ethoarena_security: DDS Security for labs (docs/labs.md): the CAs, lab identities and signed
# permissions (OpenSSL libcrypto), the governance and permissions documents, and the <Security>
# fragment of a lab's Cyclone DDS configuration. `ethoarena security` and `launch --lab` use it.
find_package(OpenSSL REQUIRED COMPONENTS Crypto)
add_library(ethoarena_security STATIC src/pki.cpp src/documents.cpp)
add_library(ethoarena::security ALIAS ethoarena_security)
target_include_directories(ethoarena_security PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(ethoarena_security PUBLIC ethoarena_common ethoarena_launch_file
  PRIVATE OpenSSL::Crypto fmt::fmt)
