// ethoarena-arena: the World of the Strange Situation Test, its clock and its camera.
#include <string>
#include <vector>

#include "ethoarena/arena/arena_component.hpp"

int main(int argc, char** argv) {
  // `--frames-out DIR` is shorthand for `--param frames_out=DIR`.
  std::vector<std::string> args(argv, argv + argc);
  for (std::size_t i = 1; i < args.size(); ++i) {
    if (args[i] == "--frames-out" && i + 1 < args.size()) {
      args[i] = "--param";
      args[i + 1] = "frames_out=" + args[i + 1];
    } else if (args[i].rfind("--frames-out=", 0) == 0) {
      args[i] = "--param=frames_out=" + args[i].substr(13);
    }
  }
  std::vector<char*> argv2;
  for (auto& a : args)
    argv2.push_back(a.data());
  ethoarena::arena::ArenaComponent arena;
  return ethoarena::runtime::run_component(
      arena, static_cast<int>(argv2.size()), argv2.data(),
      {.name = "arena",
       .description =
           "ethoarena-arena: the SST room (Bullet World), its clock and offscreen camera",
       .rate_hz = 1000.0});
}
