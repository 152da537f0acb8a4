// ethoarena-homecare-resident: the resident (day routine and incidents)
#include "ethoarena/homecare_parts/resident_part.hpp"

int main(int argc, char** argv) {
  ethoarena::homecare_parts::ResidentPart part;
  return ethoarena::runtime::run_component(
      part, argc, argv,
      {.name = "resident",
       .description = "ethoarena-homecare-resident: the resident (day routine and incidents)"});
}
