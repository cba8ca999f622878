// The narrow phase (collide, distance and their kernels), compiled once for ece::core.
#include "ece/geometry/detail/collision_dispatch.hpp"
