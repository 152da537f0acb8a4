#include "ethoarena/interfaces/known_types.hpp"

#include "ethoarena/demo_dds/topics.hpp"
#include "ethoarena/homecare_dds/topics.hpp"
#include "ethoarena/ispace_dds/topics.hpp"
#include "ethoarena/sst_dds/topics.hpp"

namespace ethoarena::interfaces {

runtime::TypeRegistry known_types() {
  runtime::TypeRegistry registry = runtime::with_runtime_types();
  sst_dds::add_sst_types(registry);
  ispace_dds::add_ispace_types(registry);
  demo_dds::add_demo_types(registry);
  homecare_dds::add_homecare_types(registry);
  return registry;
}

}  // namespace ethoarena::interfaces
