// Writes the identity-tag textures the world builder maps onto the tag props:
// OUT_DIR/aruco_4x4_50_<id>.png for ids 0..9 (OpenCV DICT_4X4_50).
//
// Layout of each image (square, 8 cells of kCellPx pixels): a 1-cell white quiet border
// around the 6-cell marker (its own 1-cell black border plus the 4x4 bits), so that a tag
// printed at kTagSide = 8 cm has a 6 cm black square. Image row 0 is the tag's top edge
// (its +y side), column 0 its left edge (its -x side), seen from the face that carries it.
// 8-bit grey PNG; the output depends only on OpenCV's dictionary and libpng/zlib, so it is
// regenerated bit for bit (scripts/make_tags.sh).
#include <cstdio>
#include <string>

#include <opencv2/aruco.hpp>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

namespace {

constexpr int kCellPx = 16;        // pixels per marker cell
constexpr int kMarkerCells = 6;    // 4x4 bits + the marker's black border
constexpr int kQuietCells = 1;     // white border on each side
constexpr int kFirstId = 0, kLastId = 9;

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s OUT_DIR\n", argv[0]);
    return 2;
  }
  const std::string out_dir = argv[1];
  const cv::Ptr<cv::aruco::Dictionary> dict = cv::aruco::getPredefinedDictionary(cv::aruco::DICT_4X4_50);
  const int marker_px = kMarkerCells * kCellPx;
  const int side_px = (kMarkerCells + 2 * kQuietCells) * kCellPx;
  for (int id = kFirstId; id <= kLastId; ++id) {
    cv::Mat marker;
    cv::aruco::drawMarker(dict, id, marker_px, marker, 1);
    cv::Mat tag(side_px, side_px, CV_8UC1, cv::Scalar(255));
    marker.copyTo(tag(cv::Rect(kQuietCells * kCellPx, kQuietCells * kCellPx, marker_px, marker_px)));
    const std::string path = out_dir + "/aruco_4x4_50_" + std::to_string(id) + ".png";
    // Fixed compression settings: the bytes do not depend on OpenCV's defaults.
    const std::vector<int> params = {cv::IMWRITE_PNG_COMPRESSION, 9, cv::IMWRITE_PNG_STRATEGY,
                                     cv::IMWRITE_PNG_STRATEGY_DEFAULT};
    if (!cv::imwrite(path, tag, params)) {
      std::fprintf(stderr, "%s: cannot write\n", path.c_str());
      return 1;
    }
    std::printf("%s\n", path.c_str());
  }
  return 0;
}
