// ethoarena-console: the operator console of a running Strange Situation Test (docs/console.md).
#include "ethoarena/console/console_component.hpp"

int main(int argc, char** argv) {
  auto args = ethoarena::console::expand_shorthands(argc, argv);
  std::vector<char*> argv2;
  for (auto& a : args)
    argv2.push_back(a.data());
  ethoarena::console::ConsoleComponent console;
  return ethoarena::runtime::run_component(
      console, static_cast<int>(argv2.size()), argv2.data(),
      {.name = "console",
       .description = "ethoarena-console [--listen HOST:PORT] [--tokens FILE] [--tls-cert F "
                      "--tls-key F]: the operator console (HTTP + WebSocket) of a running SST",
       .rate_hz = 10});
}
