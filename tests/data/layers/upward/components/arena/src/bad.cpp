#include "ethoarena/dog_brain/dog_brain_component.hpp"
