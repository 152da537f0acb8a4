#pragma once
// Shared by the behaviours tests: the committed learned components (scenes/sst/rulebases/learned/)
// and the learner options they were learned with (docs/friq.md, "Learned behaviour components").
#include <filesystem>
#include <string>

#include "ethoarena/behaviours/registration.hpp"
#include "ethoarena/friq/learner.hpp"
#include "ethoarena/friq/registry.hpp"

namespace ethoarena::behaviours::testing {

inline std::filesystem::path learned_dir() {
  return std::filesystem::path(ETHOARENA_SOURCE_DIR) / "scenes" / "sst" / "rulebases" / "learned";
}

inline friq::Problem problem(const std::string& id) {
  register_sst_environments();
  return friq::make_problem(id);
}

/// `friq train <id> --keep-newest --update gradient` (seed 0): the committed learned.csv files.
inline friq::LearnerOptions learner_options() {
  friq::LearnerOptions o;
  o.update = friq::UpdateForm::kGradient;
  o.exclude_newest_rule = false;
  return o;
}

}  // namespace ethoarena::behaviours::testing
