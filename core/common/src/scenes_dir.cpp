#include "ethoarena/common/scenes_dir.hpp"

#include <fmt/format.h>

#include <cstdlib>
#include <system_error>

#include "ethoarena/common/error.hpp"

namespace ethoarena {

std::filesystem::path find_scenes_dir(std::string_view marker, std::string_view source_scenes) {
  namespace fs = std::filesystem;
  auto ok = [&](const fs::path& p) {
    std::error_code ec;
    return fs::exists(p / marker, ec);
  };
  if (const char* env = std::getenv("ETHOARENA_SCENES"); env && *env) {
    if (!ok(env)) {
      throw Error(ErrorCategory::kIo, fmt::format("ETHOARENA_SCENES={} has no {}", env, marker));
    }
    return env;
  }
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    for (fs::path dir = exe.parent_path(); !dir.empty(); dir = dir.parent_path()) {
      if (ok(dir / "scenes")) return dir / "scenes";
      if (ok(dir / "share" / "ethoarena" / "scenes")) return dir / "share" / "ethoarena" / "scenes";
      if (dir == dir.parent_path()) break;
    }
  }
  if (!source_scenes.empty() && ok(fs::path(source_scenes))) return fs::path(source_scenes);
  throw Error(ErrorCategory::kIo,
              fmt::format("cannot find the scenes directory ({}): set ETHOARENA_SCENES", marker));
}

}  // namespace ethoarena
