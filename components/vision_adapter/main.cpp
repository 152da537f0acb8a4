// ethoarena-vision-adapter --listen ADDR:PORT --map FILE [--calibration FILE]
//   [--allow ADDR[/PREFIX]]... [runtime options]
#include "ethoarena/ispace_io/args.hpp"
#include "ethoarena/vision_adapter/vision_adapter.hpp"

int main(int argc, char** argv) {
  auto args = ethoarena::ispace_io::rewrite_device_flags(argc, argv,
                                                         {{"--listen", "listen"},
                                                          {"--map", "map"},
                                                          {"--calibration", "calibration"},
                                                          {"--max-age-ms", "max_age_ms"},
                                                          {"--allow", "allow"}},
                                                         {"--allow"});
  auto args_v = ethoarena::ispace_io::to_argv(args);
  ethoarena::vision_adapter::VisionAdapter adapter;
  return ethoarena::runtime::run_component(
      adapter, static_cast<int>(args.size()), args_v.data(),
      {.name = "vision_adapter",
       .description = "Intelligent Space: vision UDP -> device poses",
       .rate_hz = 20});
}
