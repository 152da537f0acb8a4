// ethoarena-dog-brain: the SST dog's fuzzy automaton as a process.
#include "ethoarena/dog_brain/dog_brain_component.hpp"

int main(int argc, char** argv) {
  ethoarena::dog_brain::DogBrainComponent brain;
  return ethoarena::runtime::run_component(
      brain, argc, argv,
      {.name = "dog_brain",
       .description = "ethoarena-dog-brain: the SST dog model (FRI fuzzy automaton)"});
}
