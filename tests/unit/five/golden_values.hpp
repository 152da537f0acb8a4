#pragma once
// The golden values of tests/data/five/golden.txt (from the dissertation and the reference code,
// not from this code) and a 5-significant-digit comparison; used by the FIVE and FRIQ tests.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <string>

namespace ethoarena::five::testing {

inline std::map<std::string, double> golden() {
  std::ifstream in(std::string(ETHOARENA_TEST_DATA_DIR) + "/five/golden.txt");
  EXPECT_TRUE(in) << "tests/data/five/golden.txt missing";
  std::map<std::string, double> g;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream ls(line);
    std::string key;
    double v = 0;
    ls >> key >> v;
    g[key] = v;
  }
  return g;
}

// Both values rounded to 5 significant digits must be equal.
inline double Round5(double v) {
  const double scale = std::pow(10.0, 4 - std::floor(std::log10(std::abs(v))));
  return std::round(v * scale) / scale;
}
inline void ExpectSignificant(double actual, double expected) {
  EXPECT_DOUBLE_EQ(Round5(actual), Round5(expected)) << "actual " << actual;
}

}  // namespace ethoarena::five::testing
