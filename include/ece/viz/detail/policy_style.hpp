// ece/viz/detail/policy_style.hpp — the sizes of a policy picture (viz/draw_policy.hpp), apart
// from the drawing code so that a caller of the compiled drawPolicy parses no layout code.
#pragma once

#include <cstddef>

namespace ece::viz {

struct PolicyDrawingStyle {
  double cell_height = 30.0;     ///< px, a belief box
  double layer_gap = 44.0;       ///< px between layers (edges and their probabilities)
  double min_cell_width = 30.0;  ///< px
  std::size_t label_chars = 12;  ///< longer labels are cut with "…" (full text in the tooltip)
  double top = 70.0;             ///< px above the first layer (title and legend)
  double max_strip_width = 640;  ///< px; a longer run of beliefs continues one layer lower
};

}  // namespace ece::viz
