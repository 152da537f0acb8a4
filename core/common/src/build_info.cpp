#include "ethoarena/common/build_info.hpp"

// ETHOARENA_GIT_COMMIT is defined for this file only (core/common/CMakeLists.txt), so a new
// commit recompiles one file, not the tree.
#ifndef ETHOARENA_GIT_COMMIT
#define ETHOARENA_GIT_COMMIT "unknown"
#endif

namespace ethoarena {

std::string_view program_version() noexcept {
  return ETHOARENA_VERSION;
}

std::string_view program_commit() noexcept {
  return ETHOARENA_GIT_COMMIT;
}

}  // namespace ethoarena
