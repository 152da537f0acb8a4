// ethoarena-homecare-caregiver: the caregiver (receives and acknowledges alerts)
#include "ethoarena/homecare_parts/caregiver_part.hpp"

int main(int argc, char** argv) {
  ethoarena::homecare_parts::CaregiverPart part;
  return ethoarena::runtime::run_component(
      part, argc, argv,
      {.name = "caregiver",
       .description =
           "ethoarena-homecare-caregiver: the caregiver (receives and acknowledges alerts)"});
}
