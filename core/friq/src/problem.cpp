#include "ethoarena/friq/problem.hpp"

#include "ethoarena/friq/environment.hpp"

namespace ethoarena::friq {

std::unique_ptr<Environment> Problem::environment() const {
  return std::make_unique<TimeLimit>(make_environment(), parameters.max_steps);
}

}  // namespace ethoarena::friq
