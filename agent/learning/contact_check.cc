#include "agent/learning/contact_check.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace irl::agent::learning {

std::array<std::vector<int>, 2> PressedPixels(const ShapeImage& shape, const std::array<PadPatch, 2>& pads,
                                              const ContactCheckOptions& o) {
  const int n = shape.size;
  if (n <= 0 || shape.pixels.size() != static_cast<std::size_t>(n) * n || !(shape.metres_per_px > 0.0))
    throw std::invalid_argument("PressedPixels: invalid shape");
  const double depth = o.contact_depth_m / shape.metres_per_px;
  std::array<std::vector<int>, 2> out;
  for (int k = 0; k < 2; ++k) {
    const PadPatch& p = pads[k];
    const Eigen::Vector2d d = p.closing_dir_crop.normalized();
    const Eigen::Vector2d across(-d.y(), d.x());
    const double extent = 0.5 * (std::abs(d.x()) + std::abs(d.y()));  // half a pixel square's projection
    for (int row = 0; row < n; ++row)
      for (int col = 0; col < n; ++col) {
        if (!shape.at(col, row)) continue;
        const Eigen::Vector2d q = Eigen::Vector2d(col, row) - p.centre_crop;
        if (std::abs(q.dot(across)) >= p.half_width_px + extent) continue;
        const double a = q.dot(d) - p.half_thickness_px;  // along the closing direction, from the face
        if (a + extent > 0.0 && a - extent < depth) out[k].push_back(row * n + col);
      }
  }
  return out;
}

bool ContactWrong(const ShapeImage& shape, const LabelMap& labels, const GraspPixel& pixel,
                  const std::optional<std::array<PadPatch, 2>>& pads, const std::vector<std::uint8_t>* foreign,
                  const ContactCheckOptions& o) {
  if (labels.size != shape.size || labels.labels.size() != shape.pixels.size())
    throw std::invalid_argument("ContactWrong: label map and shape sizes differ");
  if (foreign && foreign->size() != shape.pixels.size())
    throw std::invalid_argument("ContactWrong: foreign mask and shape sizes differ");
  if (!pixel.valid || !pads) return true;
  const std::array<std::vector<int>, 2> pressed = PressedPixels(shape, *pads, o);
  for (const std::vector<int>& pad : pressed) {
    if (pad.empty()) return true;
    int authorised = 0;
    for (int i : pad) {
      if ((foreign && (*foreign)[i]) || labels.labels[i] == -1) return true;
      authorised += labels.labels[i] == 1;
    }
    if (authorised < o.min_authorised_fraction * static_cast<double>(pad.size())) return true;
  }
  return false;
}

double ContactRisk(const ShapeImage& shape, const GraspMap& map, const GraspPixel& pixel,
                   const std::optional<std::array<PadPatch, 2>>& pads, const ContactCheckOptions& o) {
  if (map.size != shape.size || map.values.size() != shape.pixels.size())
    throw std::invalid_argument("ContactRisk: map and shape sizes differ");
  if (!pixel.valid || !pads) return 1.0;
  const std::array<std::vector<int>, 2> pressed = PressedPixels(shape, *pads, o);
  double c = 1.0;
  for (const std::vector<int>& pad : pressed) {
    if (pad.empty()) return 1.0;
    double sum = 0.0, low = 1.0;
    for (int i : pad) {
      const double v = std::clamp(static_cast<double>(map.values[i]), -1.0, 1.0);
      sum += v;
      low = std::min(low, v);
    }
    c = std::min(c, 0.5 * (sum / static_cast<double>(pad.size()) + low));
  }
  return (1.0 - c) / 2.0;
}

}  // namespace irl::agent::learning
