#include "ethoarena/runtime/topic.hpp"
#include <dds/dds.h>
