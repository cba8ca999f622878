// The sphere wavefront (Algorithm 3 line 2), compiled once for ece::core.
#include "ece/workspace/detail/sphere_wavefront_impl.hpp"
