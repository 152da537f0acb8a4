// ethoarena-ping: see include/ethoarena/ping/ping_component.hpp and README.md.
#include "ethoarena/ping/ping_component.hpp"

int main(int argc, char** argv) {
  const auto component = ethoarena::ping::make_ping_component();
  return ethoarena::runtime::run_component(*component, argc, argv, ethoarena::ping::ping_info());
}
