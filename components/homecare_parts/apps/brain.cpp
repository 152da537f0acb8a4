// ethoarena-homecare-brain: the robot's brain (FRI fuzzy automaton)
#include "ethoarena/homecare_parts/brain_part.hpp"

int main(int argc, char** argv) {
  ethoarena::homecare_parts::BrainPart part;
  return ethoarena::runtime::run_component(
      part, argc, argv,
      {.name = "brain",
       .description = "ethoarena-homecare-brain: the robot's brain (FRI fuzzy automaton)"});
}
