// Bounded reading, scene and problem files, compiled once for ece::core (one unit: problem
// parsing uses the scene parser's helpers).
#include "ece/io/detail/bounded_read_impl.hpp"
#include "ece/io/detail/problem_io_impl.hpp"
#include "ece/io/detail/scene_io_impl.hpp"
