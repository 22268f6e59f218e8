// Ontology (thesis 3.1, 6.2.2): what a physical object looks like to the robot, learned
// online from one pointing demonstration: colour and shape features of its proto-object.
// Recognition is nearest-neighbour over these features with per-feature scales.
#pragma once

#include <array>

namespace irl::agent::knowledge {

struct ObjectAppearance {
  std::array<double, 3> mean_rgb{0, 0, 0};  // 0..255
  double height_m = 0.0;                    // highest point above the table
  double length_m = 0.0;                    // extent along the major axis
  double width_m = 0.0;                     // extent along the minor axis
};

// A dimensionless distance: colour difference / 40 (per channel, RMS), sizes / 15 mm
// (height) and 20 % of the length and width; 1.0 is "clearly different" on one feature.
double AppearanceDistance(const ObjectAppearance& a, const ObjectAppearance& b);

// Below this distance a proto-object is taken to be the learned object.
inline constexpr double kRecognitionThreshold = 1.0;

}  // namespace irl::agent::knowledge
