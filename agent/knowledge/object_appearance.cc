#include "agent/knowledge/object_appearance.h"

#include <algorithm>
#include <cmath>

namespace irl::agent::knowledge {

double AppearanceDistance(const ObjectAppearance& a, const ObjectAppearance& b) {
  double colour = 0.0;
  for (int c = 0; c < 3; ++c) colour += (a.mean_rgb[c] - b.mean_rgb[c]) * (a.mean_rgb[c] - b.mean_rgb[c]);
  colour = std::sqrt(colour / 3.0) / 40.0;
  const double height = (a.height_m - b.height_m) / 0.015;
  const double length = (a.length_m - b.length_m) / (0.2 * std::max({a.length_m, b.length_m, 0.02}));
  const double width = (a.width_m - b.width_m) / (0.2 * std::max({a.width_m, b.width_m, 0.02}));
  return std::sqrt(colour * colour + height * height + length * length + width * width);
}

}  // namespace irl::agent::knowledge
