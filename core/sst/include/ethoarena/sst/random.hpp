#pragma once
/// @file
/// The SST's names for the project's seeded random source (its home is
/// ethoarena/common/random.hpp).

#include "ethoarena/common/random.hpp"

namespace ethoarena::sst {

using ethoarena::derive_seed;
using ethoarena::Random;

}  // namespace ethoarena::sst
