// libFuzzer: what a browser or a token file can hand the console. parse_client_message never throws
// and bounds its work; TokenTable::parse throws only ethoarena::Error; request_token never throws.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "ethoarena/common/error.hpp"
#include "ethoarena/console/access.hpp"
#include "ethoarena/console/protocol.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const auto parsed = ethoarena::console::parse_client_message(text);
  if (const auto* c = std::get_if<ethoarena::console::ClientCommand>(&parsed))
    (void)ethoarena::console::command_name(*c);
  try {
    (void)ethoarena::console::TokenTable::parse(text, "fuzz.tokens");
  } catch (const ethoarena::Error&) {
  }
  (void)ethoarena::console::request_token(text, text, text);
  try {
    (void)ethoarena::console::parse_listen_address(text);
  } catch (const ethoarena::Error&) {
  }
  return 0;
}
