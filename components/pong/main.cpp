// ethoarena-pong: see include/ethoarena/pong/pong_component.hpp and README.md.
#include "ethoarena/pong/pong_component.hpp"

int main(int argc, char** argv) {
  const auto component = ethoarena::pong::make_pong_component();
  return ethoarena::runtime::run_component(*component, argc, argv, ethoarena::pong::pong_info());
}
