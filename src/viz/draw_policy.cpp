// A contingent policy as an SVG document (ece/viz/draw_policy.hpp), compiled once for every
// program that links ece::viz.
#include "ece/viz/draw_policy.hpp"

#include "ece/viz/detail/draw_policy_impl.hpp"
