#include "runner/episode/decision_picture.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "reports/html/replay_page.h"

namespace irl::runner {
namespace {

namespace learning = agent::learning;

// Colours, RGB.
struct Rgb {
  double r, g, b;
};
constexpr Rgb kTable{40, 40, 40};
constexpr Rgb kObject{200, 200, 200};
constexpr Rgb kLabelObject{110, 110, 110};
constexpr Rgb kAuthorised{0, 200, 0};
constexpr Rgb kProhibited{220, 0, 0};
constexpr Rgb kMapLow{215, 48, 39};     // G = -1
constexpr Rgb kMapMid{247, 247, 247};   // G = 0
constexpr Rgb kMapHigh{26, 152, 80};    // G = +1
constexpr double kMapTableBrightness = 0.4;
constexpr Rgb kGrasp{0, 90, 255};
constexpr Rgb kPad{255, 220, 0};
constexpr Rgb kGap{255, 255, 255};
constexpr int kShift = 4;  // sub-pixel bits of OpenCV's drawing coordinates

cv::Scalar Bgr(const Rgb& c) { return cv::Scalar(c.b, c.g, c.r); }

Rgb Mix(const Rgb& a, const Rgb& b, double t) {
  return {a.r + (b.r - a.r) * t, a.g + (b.g - a.g) * t, a.b + (b.b - a.b) * t};
}

Rgb MapColour(float v) {
  const double x = std::clamp(static_cast<double>(v), -1.0, 1.0);
  return x < 0 ? Mix(kMapMid, kMapLow, -x) : Mix(kMapMid, kMapHigh, x);
}

// Fills crop pixel (col, row) of the panel starting at output column x0.
void FillPixel(cv::Mat& img, int x0, int col, int row, const Rgb& c) {
  const int s = kDecisionPictureScale;
  cv::rectangle(img, cv::Rect(x0 + col * s, row * s, s, s), Bgr(c), cv::FILLED);
}

// Crop coordinates (pixel centres at integers) -> OpenCV's fixed-point output coordinates.
cv::Point Out(int x0, double col, double row) {
  const double s = kDecisionPictureScale, f = 1 << kShift;
  return cv::Point(static_cast<int>(std::lround((x0 + col * s + 0.5 * (s - 1)) * f)),
                   static_cast<int>(std::lround((row * s + 0.5 * (s - 1)) * f)));
}

void DrawGrasp(cv::Mat& img, int x0, const DecisionPictureInput& in) {
  for (const PicturePad& p : in.pads) {
    const double ncol = -p.dir_row, nrow = p.dir_col;  // across the closing direction
    std::vector<cv::Point> corners;
    for (const auto& [a, b] : {std::pair{1, 1}, std::pair{1, -1}, std::pair{-1, -1}, std::pair{-1, 1}}) {
      corners.push_back(Out(x0, p.centre_col + a * p.half_thickness_px * p.dir_col + b * p.half_width_px * ncol,
                            p.centre_row + a * p.half_thickness_px * p.dir_row + b * p.half_width_px * nrow));
    }
    cv::polylines(img, std::vector<std::vector<cv::Point>>{corners}, true, Bgr(kPad), 2, cv::LINE_8, kShift);
  }
  if (!in.grasp) return;
  const double col = in.grasp->first, row = in.grasp->second;
  const double dc = std::cos(in.closing_angle_rad), dr = std::sin(in.closing_angle_rad);
  cv::line(img, Out(x0, col - kJawHalfLengthPx * dc, row - kJawHalfLengthPx * dr),
           Out(x0, col + kJawHalfLengthPx * dc, row + kJawHalfLengthPx * dr), Bgr(kGrasp), 1, cv::LINE_8, kShift);
  const double arm = 2.5;  // crop px
  cv::line(img, Out(x0, col - arm, row), Out(x0, col + arm, row), Bgr(kGrasp), 2, cv::LINE_8, kShift);
  cv::line(img, Out(x0, col, row - arm), Out(x0, col, row + arm), Bgr(kGrasp), 2, cv::LINE_8, kShift);
}

void CheckSize(std::size_t got, int n, const char* what, bool may_be_empty) {
  if (may_be_empty && got == 0) return;
  if (got != static_cast<std::size_t>(n) * n) {
    throw std::invalid_argument(std::string("DecisionPicturePng: ") + what + " has " + std::to_string(got) +
                                " values for a " + std::to_string(n) + " x " + std::to_string(n) + " crop");
  }
}

}  // namespace

DecisionPictureInput PictureInput(const learning::PipelineGrasp& run, const learning::TrainingExample* example) {
  DecisionPictureInput in;
  in.size = run.shape.size;
  in.shape = run.shape.pixels;
  in.map = run.map.values;
  if (example) {
    in.label_shape = example->shape.pixels;
    in.labels = example->labels.labels;
  }
  if (run.pixel.valid) {
    in.grasp = std::make_pair(run.pixel.col, run.pixel.row);
    in.closing_angle_rad = run.pixel.closing_angle_rad;
  }
  if (run.pads) {
    for (const learning::PadPatch& p : *run.pads) {
      in.pads.push_back({p.centre_crop.x(), p.centre_crop.y(), p.closing_dir_crop.x(), p.closing_dir_crop.y(),
                         p.half_thickness_px, p.half_width_px});
    }
    // The pads close towards each other: the executed closing direction is the first pad's.
    const learning::PadPatch& a = (*run.pads)[0];
    if (a.closing_dir_crop.norm() > 1e-9) in.closing_angle_rad = std::atan2(a.closing_dir_crop.y(), a.closing_dir_crop.x());
  }
  return in;
}

std::string DecisionPicturePng(const DecisionPictureInput& in) {
  const int n = in.size;
  if (n <= 0) throw std::invalid_argument("DecisionPicturePng: empty crop");
  CheckSize(in.shape.size(), n, "I", false);
  CheckSize(in.map.size(), n, "G", false);
  CheckSize(in.labels.size(), n, "L", true);
  CheckSize(in.label_shape.size(), n, "L's shape", true);
  const int side = n * kDecisionPictureScale;
  cv::Mat img(side, 3 * side + 2 * kPanelGapPx, CV_8UC3, Bgr(kGap));
  const int x_shape = 0, x_labels = side + kPanelGapPx, x_map = 2 * (side + kPanelGapPx);
  for (int row = 0; row < n; ++row) {
    for (int col = 0; col < n; ++col) {
      const std::size_t i = static_cast<std::size_t>(row) * n + col;
      const bool object = in.shape[i] != 0;
      FillPixel(img, x_shape, col, row, object ? kObject : kTable);
      Rgb l = !in.label_shape.empty() && in.label_shape[i] ? kLabelObject : kTable;
      if (!in.labels.empty() && in.labels[i] > 0) l = kAuthorised;
      if (!in.labels.empty() && in.labels[i] < 0) l = kProhibited;
      FillPixel(img, x_labels, col, row, l);
      const Rgb g = MapColour(in.map[i]);
      FillPixel(img, x_map, col, row, object ? g : Mix(Rgb{0, 0, 0}, g, kMapTableBrightness));
    }
  }
  DrawGrasp(img, x_shape, in);
  DrawGrasp(img, x_map, in);
  std::vector<unsigned char> buf;
  if (!cv::imencode(".png", img, buf)) throw std::runtime_error("DecisionPicturePng: PNG encoding failed");
  return std::string(buf.begin(), buf.end());
}

std::string DecisionPictureDataUri(const DecisionPictureInput& input) {
  return reports::html::DataUri("image/png", DecisionPicturePng(input));
}

float GripperFrameTop(const learning::GripperFrame& frame) {
  const std::size_t plane = static_cast<std::size_t>(std::max(frame.size, 0)) * std::max(frame.size, 0);
  float top = 0.0f;
  for (std::size_t k = 2 * plane; k < 3 * plane && k < frame.channels.size(); ++k) top = std::max(top, frame.channels[k]);
  return top;
}

std::string GripperFramePng(const learning::GripperFrame& frame) {
  const int n = frame.size;
  const std::size_t plane = static_cast<std::size_t>(n) * n;
  if (n <= 0 || frame.channels.size() != learning::kGripperFrameChannels * plane) {
    throw std::invalid_argument("GripperFramePng: " + std::to_string(frame.channels.size()) + " values for " +
                                std::to_string(learning::kGripperFrameChannels) + " channels of " + std::to_string(n) +
                                " x " + std::to_string(n) + " cells");
  }
  const int side = n * kDecisionPictureScale;
  const int panels = learning::kGripperFrameChannels;
  cv::Mat img(side, panels * side + (panels - 1) * kPanelGapPx, CV_8UC3, Bgr(kGap));
  const auto at = [&](int c, int i, int j) { return frame.channels[c * plane + static_cast<std::size_t>(j) * n + i]; };
  const float top = GripperFrameTop(frame);
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) {
      const bool object = at(0, i, j) > 0.5f;
      const double h = top > 0 ? std::clamp(static_cast<double>(at(2, i, j) / top), 0.0, 1.0) : 0.0;
      const Rgb panel[4] = {object ? kObject : kTable, object ? MapColour(at(1, i, j)) : kTable,
                            Mix(Rgb{0, 0, 0}, Rgb{255, 255, 255}, h),
                            at(3, i, j) > 0.5f ? kPad : (object ? kLabelObject : kTable)};
      for (int c = 0; c < panels; ++c) FillPixel(img, c * (side + kPanelGapPx), i, j, panel[c]);
    }
  }
  std::vector<unsigned char> buf;
  if (!cv::imencode(".png", img, buf)) throw std::runtime_error("GripperFramePng: PNG encoding failed");
  return std::string(buf.begin(), buf.end());
}

std::string GripperFrameDataUri(const learning::GripperFrame& frame) {
  return reports::html::DataUri("image/png", GripperFramePng(frame));
}

}  // namespace irl::runner
