// libFuzzer target: the launch-file parser on arbitrary text. Binaries are not looked up and no
// `--describe` is run, so every input exercises the YAML limits and the field checks; any
// exception other than ethoarena::Error, a crash, a leak or a timeout is a finding.
#include <cstddef>
#include <cstdint>
#include <string>

#include "ethoarena/common/error.hpp"
#include "ethoarena/launch/launch_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  ethoarena::launch::ParseOptions options;
  options.resolve_binaries = false;
  options.check_parameters = false;
  // The variables `ethoarena sst run` fills in, so deploy/launch/sst.yaml parses as a seed.
  for (const char* name : {"seed", "scenario", "profile", "model", "out", "frames_out",
                           "frame_rate", "clock", "sync"}) {
    options.variables[name] = "1";
  }
  try {
    (void)ethoarena::launch::parse_launch_text(text, "fuzz.yaml", options);
  } catch (const ethoarena::Error&) {
  }
  // Once more without values: a file with `args:` then runs on its defaults (with the values
  // above, an argument it does not declare stops it early).
  options.variables.clear();
  try {
    const auto spec = ethoarena::launch::parse_launch_text(text, "fuzz.yaml", options);
    (void)ethoarena::launch::describe_arguments(spec.args);
  } catch (const ethoarena::Error&) {
  }
  return 0;
}
