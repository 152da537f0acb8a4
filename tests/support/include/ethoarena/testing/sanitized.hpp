#pragma once
// Whether this test binary is the AddressSanitizer build (deploy/test.sh, stage 2). The statistical
// runs that take minutes there (tens of full tests or several simulated days per case) skip
// themselves or shrink: the Release build runs them whole, and the sanitizers see the same code
// paths through the shorter tests. ETHOARENA_SANITIZED_BUILD is set by ethoarena_gtest()
// (cmake/EthoarenaHelpers.cmake) from the ETHOARENA_SANITIZE option.

namespace ethoarena::testing {

#if defined(ETHOARENA_SANITIZED_BUILD) && ETHOARENA_SANITIZED_BUILD
inline constexpr bool kSanitizedBuild = true;
#else
inline constexpr bool kSanitizedBuild = false;
#endif

}  // namespace ethoarena::testing
