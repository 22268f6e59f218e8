#include "agent/learning/gripper_grasp.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <vector>

namespace irl::agent::learning {
namespace {

double NormaliseHalfTurn(double a) {  // to (-pi/2, pi/2]
  a = std::remainder(a, M_PI);
  if (a <= -M_PI / 2.0) a += M_PI;
  return a;
}

// The pads' geometry in crop pixels.
struct PadPx {
  double half_width, thickness, open, finger;
};

PadPx InPixels(const GripperGeometry& g, double metres_per_px) {
  return {0.5 * g.pad_width_m / metres_per_px, g.pad_thickness_m / metres_per_px, 0.5 * g.stroke_m / metres_per_px,
          g.finger_thickness_m / metres_per_px};
}

// Where the jaws close: the closing line through `centre` along d, and each object pixel's
// signed coordinates along (a) and across (b) it.
struct Line {
  Eigen::Vector2d centre, d, n;
  double extent;  // half the projection of a unit pixel square on d (and on n)
};

Line MakeLine(const Eigen::Vector2d& centre, double angle) {
  Line l;
  l.centre = centre;
  l.d = Eigen::Vector2d(std::cos(angle), std::sin(angle));
  l.n = Eigen::Vector2d(-l.d.y(), l.d.x());
  l.extent = 0.5 * (std::abs(l.d.x()) + std::abs(l.d.y()));
  return l;
}

PadClosing Close(const ShapeImage& shape, const Line& l, const PadPx& p) {
  PadClosing c;
  double plus = -std::numeric_limits<double>::infinity(), minus = std::numeric_limits<double>::infinity();
  const int n = shape.size;
  for (int row = 0; row < n; ++row)
    for (int col = 0; col < n; ++col) {
      if (!shape.at(col, row)) continue;
      const Eigen::Vector2d q = Eigen::Vector2d(col, row) - l.centre;
      if (std::abs(q.dot(l.n)) >= p.half_width + l.extent) continue;  // beside the pads
      const double a = q.dot(l.d), lo = a - l.extent, hi = a + l.extent;
      if ((hi > p.open && lo < p.open + p.finger) || (lo < -p.open && hi > -p.open - p.finger)) c.blocked = true;
      if (hi <= p.open && lo >= -p.open) {
        plus = std::max(plus, hi);
        minus = std::min(minus, lo);
      }
    }
  c.feasible = !c.blocked && plus >= minus;
  if (!c.feasible) return c;
  c.contact_minus = minus;
  c.contact_plus = plus;
  const double ht = 0.5 * p.thickness;
  c.pads[0] = {l.centre + (minus - ht) * l.d, l.d, ht, p.half_width};
  c.pads[1] = {l.centre + (plus + ht) * l.d, -l.d, ht, p.half_width};
  return c;
}

// What the pads press at contact: the values of G on the object pixels under each pad's width
// within `depth` of its inner face (inward), and how flush each pad is: the across-extent of its
// pressed pixels over the across-extent of the closed-on piece under the pads (1 = the pad
// touches along the whole piece, small = on a corner).
struct Press {
  std::vector<float> minus, plus;
  double flush = 0.0;      // min over the two pads
  double antipodal = 0.0;  // min over the two pads of cos(contact normal, pad motion), in [-1, 1]
};

// I smoothed by the binomial kernel [1 4 6 4 1] / 16 in each direction (about 1 px standard
// deviation), then its central-difference gradient per pixel: on the object's boundary the
// gradient points inward, along the inward surface normal of the outline (crop px).
std::vector<Eigen::Vector2d> InwardNormals(const ShapeImage& shape) {
  const int n = shape.size;
  constexpr double k[5] = {1.0 / 16, 4.0 / 16, 6.0 / 16, 4.0 / 16, 1.0 / 16};
  const auto clampi = [n](int i) { return std::clamp(i, 0, n - 1); };
  std::vector<double> tmp(static_cast<std::size_t>(n) * n, 0.0), blur(tmp.size(), 0.0);
  for (int row = 0; row < n; ++row)
    for (int col = 0; col < n; ++col) {
      double s = 0.0;
      for (int j = -2; j <= 2; ++j) s += k[j + 2] * shape.at(clampi(col + j), row);
      tmp[static_cast<std::size_t>(row) * n + col] = s;
    }
  for (int row = 0; row < n; ++row)
    for (int col = 0; col < n; ++col) {
      double s = 0.0;
      for (int j = -2; j <= 2; ++j) s += k[j + 2] * tmp[static_cast<std::size_t>(clampi(row + j)) * n + col];
      blur[static_cast<std::size_t>(row) * n + col] = s;
    }
  std::vector<Eigen::Vector2d> g(blur.size(), Eigen::Vector2d::Zero());
  const auto at = [&](int col, int row) { return blur[static_cast<std::size_t>(clampi(row)) * n + clampi(col)]; };
  for (int row = 0; row < n; ++row)
    for (int col = 0; col < n; ++col)
      g[static_cast<std::size_t>(row) * n + col] =
          0.5 * Eigen::Vector2d(at(col + 1, row) - at(col - 1, row), at(col, row + 1) - at(col, row - 1));
  return g;
}

// cos of the angle between the mean inward normal of a pad's pressed pixels and the pad's motion
// (1: the pad meets the surface square on; 0 or less: it slides along it).
double Alignment(const Eigen::Vector2d& normal_sum, const Eigen::Vector2d& motion) {
  const double norm = normal_sum.norm();
  return norm > 1e-12 ? normal_sum.dot(motion) / norm : 0.0;
}

void Pressed(const ShapeImage& shape, const GraspMap& map, const std::vector<Eigen::Vector2d>& normals,
             const Line& l, const PadPx& p, const PadClosing& c, double depth, Press* out) {
  out->minus.clear();
  out->plus.clear();
  Eigen::Vector2d normal_minus = Eigen::Vector2d::Zero(), normal_plus = Eigen::Vector2d::Zero();
  constexpr double kInf = std::numeric_limits<double>::infinity();
  double lo_b[3] = {kInf, kInf, kInf}, hi_b[3] = {-kInf, -kInf, -kInf};  // minus pad, plus pad, piece
  const auto extend = [&](int i, double b) {
    lo_b[i] = std::min(lo_b[i], b);
    hi_b[i] = std::max(hi_b[i], b);
  };
  const int n = shape.size;
  for (int row = 0; row < n; ++row)
    for (int col = 0; col < n; ++col) {
      if (!shape.at(col, row)) continue;
      const Eigen::Vector2d q = Eigen::Vector2d(col, row) - l.centre;
      const double b = q.dot(l.n);
      if (std::abs(b) >= p.half_width + l.extent) continue;
      const double a = q.dot(l.d), lo = a - l.extent, hi = a + l.extent;
      if (hi > p.open || lo < -p.open) continue;  // outside the closed-on piece
      extend(2, b);
      const Eigen::Vector2d& normal = normals[static_cast<std::size_t>(row) * n + col];
      if (lo < c.contact_minus + depth) {
        out->minus.push_back(map.at(col, row));
        normal_minus += normal;
        extend(0, b);
      }
      if (hi > c.contact_plus - depth) {
        out->plus.push_back(map.at(col, row));
        normal_plus += normal;
        extend(1, b);
      }
    }
  const double piece = hi_b[2] - lo_b[2] + 2.0 * l.extent;
  out->flush = (std::min(hi_b[0] - lo_b[0], hi_b[1] - lo_b[1]) + 2.0 * l.extent) / piece;
  out->antipodal = std::min(Alignment(normal_minus, l.d), Alignment(normal_plus, -l.d));
}

// Object pixels in decreasing G (row-major first on ties), each farther than `separation` (px)
// from every one kept before, at most `k`.
std::vector<int> Peaks(const ShapeImage& shape, const GraspMap& map, int k, double separation) {
  const int n = shape.size;
  std::vector<int> order;
  for (int i = 0; i < n * n; ++i)
    if (shape.pixels[i]) order.push_back(i);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return map.values[a] > map.values[b]; });
  std::vector<int> kept;
  const double s2 = separation * separation;
  for (int i : order) {
    if (static_cast<int>(kept.size()) >= k) break;
    bool far = true;
    for (int j : kept) {
      const double dc = i % n - j % n, dr = i / n - j / n;
      if (dc * dc + dr * dr <= s2) far = false;
    }
    if (far) kept.push_back(i);
  }
  return kept;
}

double Mean(const std::vector<float>& v) {
  double s = 0.0;
  for (float x : v) s += x;
  return s / static_cast<double>(v.size());
}

}  // namespace

double PinchWidth(const Eigen::Vector3d& thumb, const Eigen::Vector3d& index, double marker_radius_m) {
  return std::max(0.0, (thumb - index).norm() - 2.0 * marker_radius_m);
}

PadClosing ClosePads(const ShapeImage& shape, const Eigen::Vector2d& centre_crop, double closing_angle_rad,
                     const GripperGeometry& gripper) {
  if (!(shape.metres_per_px > 0)) throw std::invalid_argument("ClosePads: shape.metres_per_px must be > 0");
  return Close(shape, MakeLine(centre_crop, closing_angle_rad), InPixels(gripper, shape.metres_per_px));
}

GripperGrasp GripperAwareGrasp(const ShapeImage& shape, const GraspMap& map, const GripperGraspOptions& options) {
  if (map.size != shape.size || map.values.size() != shape.pixels.size())
    throw std::invalid_argument("GripperAwareGrasp: map and shape sizes differ");
  if (options.peaks < 1 || options.angles < 1)
    throw std::invalid_argument("GripperAwareGrasp: peaks and angles must be >= 1");
  if (!(shape.metres_per_px > 0)) throw std::invalid_argument("GripperAwareGrasp: shape.metres_per_px must be > 0");
  if (!(options.contact_depth_m > 0)) throw std::invalid_argument("GripperAwareGrasp: contact_depth_m must be > 0");
  if (!(options.position_tolerance > 0) || !(options.end_contrast_full > 0))
    throw std::invalid_argument("GripperAwareGrasp: position_tolerance and end_contrast_full must be > 0");
  std::vector<double> widths;  // the positive ones (a pinch narrower than its markers says nothing)
  for (double w : options.pinch_widths_m)
    if (w > 0) widths.push_back(w);
  const double widest = widths.empty() ? 0.0 : *std::max_element(widths.begin(), widths.end());
  const PadPx p = InPixels(options.gripper, shape.metres_per_px);
  const double depth = options.contact_depth_m / shape.metres_per_px;
  const int n = shape.size;
  const std::vector<Eigen::Vector2d> normals = InwardNormals(shape);
  const ShapeAxis axis = options.pinch_axis_angles_rad.empty() && options.pinch_axis_positions.empty()
                             ? ShapeAxis{}
                             : MajorAxis(shape);
  // The demonstrated closings' axial mean (angles doubled: a line and its reverse alike), its
  // length their agreement in [0, 1].
  Eigen::Vector2d prior(0, 0);
  for (double a : options.pinch_axis_angles_rad) prior += Eigen::Vector2d(std::cos(2.0 * a), std::sin(2.0 * a));
  if (!options.pinch_axis_angles_rad.empty()) prior /= static_cast<double>(options.pinch_axis_angles_rad.size());
  // The demonstrated positions along the axis: their mean, the mean of their distances from the
  // middle, and the nearness's variance; how well this crop's ends are told apart.
  const std::vector<double>& positions = options.pinch_axis_positions;
  double p_mean = 0.0, p_abs = 0.0, p_var = 0.0;
  for (double u : positions) {
    p_mean += u;
    p_abs += std::abs(u);
  }
  if (!positions.empty()) {
    p_mean /= static_cast<double>(positions.size());
    p_abs /= static_cast<double>(positions.size());
    for (double u : positions) p_var += (u - p_mean) * (u - p_mean) / static_cast<double>(positions.size());
  }
  const double s2 = options.position_tolerance * options.position_tolerance + p_var;
  const double ends = std::min(1.0, std::abs(axis.end_contrast) / options.end_contrast_full);
  const double prior_angle = std::atan2(prior.y(), prior.x());
  GripperGrasp best;
  Press press;
  for (int peak : Peaks(shape, map, options.peaks, options.peak_separation_m / shape.metres_per_px)) {
    for (int k = 0; k < options.angles; ++k) {
      ++best.candidates;
      const double angle = M_PI * k / options.angles;
      // Close, centre the tool on the chord, close again, until the chord is centred.
      Line l = MakeLine(Eigen::Vector2d(peak % n, peak / n), angle);
      PadClosing c = Close(shape, l, p);
      for (int it = 0; it < 4 && c.feasible; ++it) {
        const double mid = 0.5 * (c.contact_minus + c.contact_plus);
        if (std::abs(mid) < 1e-9) break;
        l.centre += mid * l.d;
        c = Close(shape, l, p);
      }
      if (!c.feasible || std::abs(0.5 * (c.contact_minus + c.contact_plus)) >= 1e-9) continue;
      ++best.feasible;
      Pressed(shape, map, normals, l, p, c, depth, &press);
      const double score = std::min(Mean(press.minus), Mean(press.plus));
      const double low = std::min(*std::min_element(press.minus.begin(), press.minus.end()),
                                  *std::min_element(press.plus.begin(), press.plus.end()));
      const double chord_m = (c.contact_plus - c.contact_minus) * shape.metres_per_px;
      const bool short_chord = widths.empty() || chord_m <= options.chord_factor * widest;
      const bool accepted = short_chord && low >= options.min_pad_value;
      double mismatch = 0.0;
      if (!widths.empty()) {
        mismatch = std::numeric_limits<double>::infinity();
        for (double w : widths) mismatch = std::min(mismatch, std::abs(chord_m - w) / w);
      }
      const double along =  // agreement with the demonstrated closings relative to the axis
          axis.valid ? axis.anisotropy * prior.norm() * std::cos(2.0 * (angle - axis.angle_rad) - prior_angle) : 0.0;
      double near = 0.0;  // nearness to the demonstrated positions along the axis
      if (axis.valid && !positions.empty()) {
        const double u = AxialPosition(axis, l.centre);
        const double oriented = u - p_mean, unoriented = std::abs(u) - p_abs;
        near = axis.anisotropy * (ends * std::exp(-oriented * oriented / (2.0 * s2)) +
                                  (1.0 - ends) * std::exp(-unoriented * unoriented / (2.0 * s2)));
      }
      const double rank = score + options.flush_weight * press.flush + options.antipodal_weight * press.antipodal -
                          options.width_weight * mismatch + options.axis_weight * along +
                          options.position_weight * near - options.risk_weight * std::max(0.0, options.min_pad_value - low);
      // Tiers: short, then the rest; the rank within a tier.
      const int tier = short_chord ? 1 : 0;
      const int best_tier = best.short_chord ? 1 : 0;
      const bool better = !best.pixel.valid || tier > best_tier || (tier == best_tier && rank > best.rank);
      if (!better) continue;
      best.pixel.valid = true;
      best.pixel.col = std::clamp(static_cast<int>(std::lround(l.centre.x())), 0, n - 1);
      best.pixel.row = std::clamp(static_cast<int>(std::lround(l.centre.y())), 0, n - 1);
      best.pixel.image_px = shape.CropToImage(l.centre.x(), l.centre.y());
      best.pixel.value = static_cast<float>(score);
      best.pixel.closing_angle_rad = NormaliseHalfTurn(angle);
      best.pixel.axis_angle_rad = NormaliseHalfTurn(angle + M_PI / 2.0);
      best.pads = c.pads;
      best.accepted = accepted;
      best.short_chord = short_chord;
      best.chord_m = chord_m;
      best.score = score;
      best.flush = press.flush;
      best.antipodal = press.antipodal;
      best.rank = rank;
      best.min_pressed = low;
    }
  }
  return best;
}

}  // namespace irl::agent::learning
