// Contact manifolds and the ECE graph search (paper §3.1), compiled once for ece::core.
#include "ece/sequencing/detail/ece_graph_impl.hpp"
#include "ece/sequencing/detail/manifolds_impl.hpp"
#include "ece/sequencing/detail/search_impl.hpp"
