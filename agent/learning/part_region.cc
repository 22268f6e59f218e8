#include "agent/learning/part_region.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace irl::agent::learning {
namespace {

using Mask = std::vector<std::uint8_t>;

// Distance from each object pixel to the nearest table pixel centre (pixels outside the crop are
// table), crop px; 0 on table pixels. Brute force over the table pixels next to the object and the
// crop's outer ring: the crop is small (64 x 64).
std::vector<double> DistanceToTable(const Mask& obj, int n) {
  std::vector<Eigen::Vector2d> table;
  for (int row = 0; row < n; ++row)
    for (int col = 0; col < n; ++col) {
      if (obj[static_cast<std::size_t>(row) * n + col]) continue;
      bool edge = false;
      for (int dr = -1; dr <= 1 && !edge; ++dr)
        for (int dc = -1; dc <= 1 && !edge; ++dc) {
          const int r = row + dr, c = col + dc;
          edge = r >= 0 && r < n && c >= 0 && c < n && obj[static_cast<std::size_t>(r) * n + c];
        }
      if (edge) table.emplace_back(col, row);
    }
  for (int i = -1; i <= n; ++i) {
    table.emplace_back(i, -1);
    table.emplace_back(i, n);
    table.emplace_back(-1, i);
    table.emplace_back(n, i);
  }
  std::vector<double> dist(obj.size(), 0.0);
  for (int row = 0; row < n; ++row)
    for (int col = 0; col < n; ++col) {
      const std::size_t i = static_cast<std::size_t>(row) * n + col;
      if (!obj[i]) continue;
      double best = std::numeric_limits<double>::infinity();
      for (const Eigen::Vector2d& t : table) best = std::min(best, (t - Eigen::Vector2d(col, row)).squaredNorm());
      dist[i] = std::sqrt(best);
    }
  return dist;
}

// Union of disc(c) = {p : |p - c| < D(c)} over the object pixels c with D(c) >= threshold.
Mask UnionOfDiscs(const std::vector<double>& dist, int n, double threshold) {
  Mask out(dist.size(), 0);
  for (int row = 0; row < n; ++row)
    for (int col = 0; col < n; ++col) {
      const double r = dist[static_cast<std::size_t>(row) * n + col];
      if (r <= 0 || r < threshold) continue;
      const int k = static_cast<int>(std::ceil(r));
      for (int dr = -k; dr <= k; ++dr)
        for (int dc = -k; dc <= k; ++dc) {
          const int rr = row + dr, cc = col + dc;
          if (rr < 0 || rr >= n || cc < 0 || cc >= n || dr * dr + dc * dc >= r * r) continue;
          out[static_cast<std::size_t>(rr) * n + cc] = 1;
        }
    }
  return out;
}

// The 8-connected component of `m` that contains pixel `seed`.
Mask Component(const Mask& m, int n, int seed) {
  Mask out(m.size(), 0);
  if (!m[seed]) return out;
  const std::vector<int> ids = ComponentIds(m, n);
  for (std::size_t i = 0; i < m.size(); ++i) out[i] = ids[i] == ids[seed];
  return out;
}

// 3 x 3 dilation (erode = false) or erosion (erode = true); outside the crop is table.
Mask Morph3(const Mask& m, int n, bool erode) {
  Mask out(m.size(), 0);
  for (int row = 0; row < n; ++row)
    for (int col = 0; col < n; ++col) {
      bool any = false, all = true;
      for (int dr = -1; dr <= 1; ++dr)
        for (int dc = -1; dc <= 1; ++dc) {
          const int r = row + dr, c = col + dc;
          const bool v = r >= 0 && r < n && c >= 0 && c < n && m[static_cast<std::size_t>(r) * n + c];
          any = any || v;
          all = all && v;
        }
      out[static_cast<std::size_t>(row) * n + col] = erode ? all : any;
    }
  return out;
}

// The run of band pixels along d through p0: offsets t (crop px along d, from p0) of its first
// and last samples, sampled every quarter pixel. Empty (found false) when no sample within one
// pixel of p0 along d is in the band.
struct Run {
  bool found = false;
  double lo = 0, hi = 0;
  double Length() const { return found ? hi - lo + 1.0 : 0.0; }
};

Run ChordRun(const Mask& band, int n, const Eigen::Vector2d& p0, const Eigen::Vector2d& d) {
  auto in = [&](const Eigen::Vector2d& q) {
    const long c = std::lround(q.x()), r = std::lround(q.y());
    return c >= 0 && c < n && r >= 0 && r < n && band[static_cast<std::size_t>(r) * n + c];
  };
  constexpr double kStep = 0.25;
  // A thin part may pass between the point and its pixel: start at the nearest sample within
  // one pixel along d that is in the band.
  Run run;
  double start = 0.0;
  for (double t = 0.0; t <= 1.0 && !run.found; t += kStep) {
    if (in(p0 + t * d)) run.found = true, start = t;
    else if (in(p0 - t * d)) run.found = true, start = -t;
  }
  if (!run.found) return run;
  const Eigen::Vector2d p = p0 + start * d;
  run.lo = run.hi = start;
  for (double t = kStep; in(p + t * d); t += kStep) run.hi = start + t;
  for (double t = kStep; in(p - t * d); t += kStep) run.lo = start - t;
  return run;
}

void Validate(const ShapeImage& shape, const PartRegionOptions& o) {
  if (shape.size <= 0 || shape.pixels.size() != static_cast<std::size_t>(shape.size) * shape.size)
    throw std::invalid_argument("GrowPartRegion: invalid shape");
  if (!(shape.metres_per_px > 0)) throw std::invalid_argument("GrowPartRegion: shape.metres_per_px must be > 0");
  if (!(o.thin_scale > 0) || !(o.jump_ratio > 1) || !(o.rise_ratio > 1) ||
      !(o.fall_ratio > 1) || !(o.jump_slack_px >= 0) || o.rim_steps < 0 ||
      !(o.fingertip_radius_m >= 0) || !(o.snap_radius_px >= 0) || !(o.min_opening_px >= 0) ||
      !(o.corner_px_per_r2 >= 0))
    throw std::invalid_argument("GrowPartRegion: invalid options");
}

}  // namespace

PartRegion GrowPartRegion(const ShapeImage& shape, const FingertipGesture& gesture, const PartRegionOptions& o) {
  Validate(shape, o);
  const int n = shape.size;
  PartRegion out;
  out.size = n;
  out.mask.assign(shape.pixels.size(), 0);
  Mask obj(shape.pixels.size());
  for (std::size_t i = 0; i < obj.size(); ++i) obj[i] = shape.pixels[i] ? 1 : 0;

  const Eigen::Vector2d thumb = shape.ImageToCrop(gesture.thumb_px.x(), gesture.thumb_px.y());
  const Eigen::Vector2d index = shape.ImageToCrop(gesture.index_px.x(), gesture.index_px.y());
  const Eigen::Vector2d mid = 0.5 * (thumb + index);

  // m: the object pixel nearest the midpoint (row-major first on ties).
  int seed = -1;
  double best = o.snap_radius_px * o.snap_radius_px + 1e-9;
  for (int row = 0; row < n; ++row)
    for (int col = 0; col < n; ++col) {
      if (!obj[static_cast<std::size_t>(row) * n + col]) continue;
      const double d2 = (Eigen::Vector2d(col, row) - mid).squaredNorm();
      if (d2 < best) {
        best = d2;
        seed = row * n + col;
      }
    }
  if (seed < 0) return out;
  out.on_object = true;
  out.pinch_col = seed % n;
  out.pinch_row = seed / n;
  const Eigen::Vector2d m(out.pinch_col, out.pinch_row);

  // Stage 1: the thickness band.
  const std::vector<double> dist = DistanceToTable(obj, n);
  double r0 = 0.0;
  for (int row = 0; row < n; ++row)
    for (int col = 0; col < n; ++col) {
      const double r = dist[static_cast<std::size_t>(row) * n + col];
      if (r > r0 && (Eigen::Vector2d(col, row) - m).squaredNorm() < r * r) r0 = r;
    }
  out.thickness_px = r0;
  const Mask keep = o.thin_scale * r0 >= o.min_opening_px ? UnionOfDiscs(dist, n, o.thin_scale * r0) : obj;
  Mask band(obj.size(), 0);
  for (std::size_t i = 0; i < band.size(); ++i) band[i] = obj[i] && keep[i];
  // The opening also rounds the corners of the part off: the pieces it removed that are no
  // larger than corner_px_per_r2 * (thin_scale r0)^2 are corners, not a thinner neighbour.
  {
    Mask removed(obj.size(), 0), seen(obj.size(), 0);
    for (std::size_t i = 0; i < band.size(); ++i) removed[i] = obj[i] && !band[i];
    const double corner_px = o.corner_px_per_r2 * (o.thin_scale * r0) * (o.thin_scale * r0);
    for (int i = 0; i < n * n; ++i) {
      if (!removed[i] || seen[i]) continue;
      const Mask piece = Component(removed, n, i);
      int size = 0;
      for (std::size_t j = 0; j < piece.size(); ++j) {
        size += piece[j];
        seen[j] = seen[j] || piece[j];
      }
      if (size > corner_px) continue;
      for (std::size_t j = 0; j < piece.size(); ++j) band[j] = band[j] || piece[j];
    }
  }
  band = Component(band, n, seed);
  for (std::uint8_t v : band) out.band_pixels += v;

  // Stage 2: the chord walk.
  Eigen::Vector2d d = index - thumb;
  const double span = d.norm();
  d = span > 1e-9 ? Eigen::Vector2d(d / span) : Eigen::Vector2d(1.0, 0.0);
  const Eigen::Vector2d a(-d.y(), d.x());
  const double finger_px = o.fingertip_radius_m / shape.metres_per_px;
  // The fingers' inner surfaces along d, relative to m.
  double clip_lo = (thumb - m).dot(d) + finger_px, clip_hi = (index - m).dot(d) - finger_px;
  // Centred on the pinch's line (m is a pixel, the fingers' midpoint need not be).
  const double mid_t = (mid - m).dot(d);
  clip_lo -= mid_t;
  clip_hi -= mid_t;
  clip_lo = std::min(clip_lo, -0.5);  // at least the pixel itself
  clip_hi = std::max(clip_hi, 0.5);

  // A clipped chord, along d from m, crop px. The pixels it covers: centres within half a pixel
  // of an end the run sets (its samples are pixel centres' neighbourhoods), within an end the
  // fingers' gap sets.
  struct Step {
    double lo, hi;
    double lo_margin = 0.5, hi_margin = 0.5;
  };
  auto make_step = [](double run_lo, double run_hi, double gap_lo, double gap_hi) {
    Step s{std::max(run_lo, gap_lo), std::min(run_hi, gap_hi)};
    if (gap_lo > run_lo) s.lo_margin = 0.0;
    if (gap_hi < run_hi) s.hi_margin = 0.0;
    return s;
  };
  std::vector<std::pair<int, Step>> accepted;  // (signed step index, chord)
  // A run measured from the point at `centre` along d, clipped to the fingers' gap. The gap sits
  // on the previous chord's centre line; where the part fills it (the run passes both of its
  // sides) it slides onto the run's own centre, so the line follows the part.
  auto clipped = [&](const Run& run, double centre) {
    const double lo = centre + run.lo, hi = centre + run.hi;
    if (lo < centre + clip_lo && hi > centre + clip_hi) centre = 0.5 * (lo + hi);
    return make_step(lo, hi, centre + clip_lo, centre + clip_hi);
  };
  const Run run0 = ChordRun(band, n, m, d);
  out.chord_px = run0.Length();
  const Step step0 = make_step(run0.lo, run0.hi, mid_t + clip_lo, mid_t + clip_hi);
  accepted.push_back({0, step0});
  for (int side : {-1, 1}) {
    double prev = run0.Length();
    double centre = 0.5 * (step0.lo + step0.hi);
    double narrowest = prev;  // the narrowest chord so far on this side (the pinch's included)
    const std::size_t first_of_side = accepted.size();
    std::vector<double> lengths;  // unclipped chords of this side's accepted steps
    std::string stop = "edge";
    int steps = 0;
    for (int k = 1; k <= 2 * n; ++k) {
      const Eigen::Vector2d p = m + side * k * a + centre * d;
      if (p.x() < -0.5 || p.y() < -0.5 || p.x() > n - 0.5 || p.y() > n - 0.5) {
        stop = "edge";
        break;
      }
      const Run run = ChordRun(band, n, p, d);
      const double len = run.Length();
      if (len == 0.0) {
        stop = "end";
        break;
      }
      const bool step_up = len > o.jump_ratio * prev && len - prev > o.jump_slack_px;
      // The part's typical chord: the median of this side's chords so far (the pinch's included).
      std::vector<double> sorted = lengths;
      sorted.push_back(run0.Length());
      std::nth_element(sorted.begin(), sorted.begin() + sorted.size() / 2, sorted.end());
      const double typical = sorted[sorted.size() / 2];
      const bool above_neck = len > o.rise_ratio * typical && len - typical > o.jump_slack_px;
      if (step_up || above_neck) {
        // A slow widening after a neck: the steps of the rise (wider than the neck by more
        // than one pixel) go too.
        if (!step_up) {
          while (accepted.size() > first_of_side && lengths.back() > narrowest + 1.0) {
            accepted.pop_back();
            lengths.pop_back();
            --steps;
          }
        }
        stop = "wider";
        break;
      }
      if (prev > o.jump_ratio * len && prev - len > o.jump_slack_px) {
        // A rim when the object ends within rim_steps more steps.
        std::vector<std::pair<int, Step>> rim{{side * k, clipped(run, centre)}};
        bool ends = false;
        for (int j = 1; j <= o.rim_steps && !ends; ++j) {
          const Run r = ChordRun(band, n, m + side * (k + j) * a + centre * d, d);
          if (r.Length() == 0.0) ends = true;
          else rim.push_back({side * (k + j), clipped(r, centre)});
        }
        if (ends) {
          accepted.insert(accepted.end(), rim.begin(), rim.end());
          steps += static_cast<int>(rim.size());
          stop = "end";
        } else {
          stop = "narrower";
        }
        break;
      }
      if (typical > o.fall_ratio * len && typical - len > o.jump_slack_px) {
        // Below the part's typical chord: a thinner neighbour when the chord then stays at this
        // width (within jump_slack_px) for rim_steps more steps; the part's own rounded end
        // keeps shrinking to the object's end, and the walk goes on over it.
        bool steady = true;
        for (int j = 1; j <= o.rim_steps && steady; ++j) {
          const double l = ChordRun(band, n, m + side * (k + j) * a + centre * d, d).Length();
          steady = l > 0.0 && std::abs(l - len) <= o.jump_slack_px;
        }
        if (steady) {
          stop = "narrower";
          break;
        }
      }
      const Step s = clipped(run, centre);
      narrowest = std::min(narrowest, len);
      lengths.push_back(len);
      accepted.push_back({side * k, s});
      ++steps;
      prev = len;
      centre = 0.5 * (s.lo + s.hi);
    }
    if (stop == "end") {
      // The object ends within the next step: the band pixels there, within the last chord, are
      // the part's own end (an oblique or rounded end falls between two step points).
      const std::pair<int, Step> last = accepted.size() > first_of_side ? accepted.back() : accepted.front();
      accepted.push_back({last.first + side, last.second});
    }
    (side < 0 ? out.steps_minus : out.steps_plus) = steps;
    (side < 0 ? out.stop_minus : out.stop_plus) = stop;
  }

  // The union of the clipped chords, closed, inside the band, its component that holds m.
  std::vector<const Step*> by_step(4 * n + 1, nullptr);
  for (const auto& [k, s] : accepted) by_step[static_cast<std::size_t>(k + 2 * n)] = &s;
  Mask region(obj.size(), 0);
  for (int row = 0; row < n; ++row)
    for (int col = 0; col < n; ++col) {
      const std::size_t i = static_cast<std::size_t>(row) * n + col;
      if (!band[i]) continue;
      const Eigen::Vector2d q = Eigen::Vector2d(col, row) - m;
      const long k = std::lround(q.dot(a));
      if (k < -2 * n || k > 2 * n) continue;
      const Step* s = by_step[static_cast<std::size_t>(k + 2 * n)];
      const double t = q.dot(d);
      if (s && t >= s->lo - s->lo_margin && t <= s->hi + s->hi_margin) region[i] = 1;
    }
  region = Morph3(Morph3(region, n, false), n, true);
  for (std::size_t i = 0; i < region.size(); ++i) region[i] = region[i] && band[i];
  region[seed] = 1;
  out.mask = Component(region, n, seed);
  for (std::uint8_t v : out.mask) out.pixels += v;
  return out;
}

LabelMap MakePartLabelMap(const ShapeImage& shape, const std::vector<FingertipGesture>& gestures,
                          const PartRegionOptions& options) {
  Validate(shape, options);
  LabelMap map;
  map.size = shape.size;
  map.labels.assign(shape.pixels.size(), 0);
  for (const FingertipGesture& g : gestures) {
    const PartRegion region = GrowPartRegion(shape, g, options);
    for (std::size_t i = 0; i < region.mask.size(); ++i) {
      if (!region.mask[i]) continue;
      if (g.authorised) {
        if (map.labels[i] == 0) map.labels[i] = 1;
      } else {
        map.labels[i] = -1;  // prohibited wins
      }
    }
  }
  return map;
}

}  // namespace irl::agent::learning
