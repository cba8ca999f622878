// Scene construction, broad phase and scene queries, compiled once for ece::core.
#include "ece/scene/detail/scene_bounds_impl.hpp"
#include "ece/scene/detail/scene_impl.hpp"
