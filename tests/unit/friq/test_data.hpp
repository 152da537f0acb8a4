#pragma once
// Paths of the FRIQ golden data (tests/data/friq).
#include <string>

namespace ethoarena::friq::testing {

inline std::string data_path(const std::string& name) {
  return std::string(ETHOARENA_TEST_DATA_DIR) + "/friq/" + name;
}

}  // namespace ethoarena::friq::testing
