// ethoarena-observer: codes the SST dog's behaviour from the outside view and writes the report.
#include "ethoarena/observer/observer_component.hpp"

int main(int argc, char** argv) {
  ethoarena::observer::ObserverComponent observer;
  return ethoarena::runtime::run_component(
      observer, argc, argv,
      {.name = "observer",
       .description = "ethoarena-observer: the SST observer; writes the report"});
}
