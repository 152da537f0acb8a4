// ethoarena-cyberdevice --role owner|stranger|toy --id ID: one participant of the SST.
#include <string>
#include <vector>

#include "ethoarena/cyberdevice/cyberdevice_component.hpp"

int main(int argc, char** argv) {
  // `--role R` and `--id I` are shorthands for `--param role=R` / `--param id=I`; the component's
  // name defaults to the id (or the role), which is also its lock-step participant name.
  std::vector<std::string> args(argv, argv + argc);
  std::string name;
  bool named = false;
  for (std::size_t i = 1; i < args.size(); ++i) {
    const bool role = args[i] == "--role";
    const bool id = args[i] == "--id";
    if ((role || id) && i + 1 < args.size()) {
      if (id || name.empty()) name = args[i + 1];
      args[i + 1] = std::string(role ? "role=" : "id=") + args[i + 1];
      args[i] = "--param";
    } else if (args[i] == "--name" || args[i].rfind("--name=", 0) == 0) {
      named = true;
    }
  }
  if (!named && !name.empty()) {
    args.push_back("--name");
    args.push_back(name);
  }
  std::vector<char*> argv2;
  for (auto& a : args)
    argv2.push_back(a.data());
  ethoarena::cyberdevice::CyberdeviceComponent device;
  return ethoarena::runtime::run_component(
      device, static_cast<int>(argv2.size()), argv2.data(),
      {.name = "cyberdevice",
       .description =
           "ethoarena-cyberdevice --role owner|stranger|toy --id ID: a participant of the SST"});
}
