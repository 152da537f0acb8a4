#pragma once
/// @file
/// What a report records about the program that wrote it: the version (CMake's project version)
/// and the git commit of the source tree, captured when the build was configured ("unknown" when
/// the tree was not a git checkout; "-dirty" appended when it had uncommitted changes then).

#include <string_view>

namespace ethoarena {

[[nodiscard]] std::string_view program_version() noexcept;
[[nodiscard]] std::string_view program_commit() noexcept;

}  // namespace ethoarena
