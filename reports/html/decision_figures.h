// The pictures of grasp decisions on a report page (the PNGs come from
// runner/episode/decision_picture.h as data: URIs; this file only lays them out). A picture is
// {"kind": "success"|"failure"|"decision", "caption": text, "src": image source}.
#pragma once

#include <string>

#include "reports/html/json_fields.h"

namespace irl::reports::html {

// What the three panels of a decision picture show, as one sentence for the page.
extern const char* const kDecisionPictureLegend;
// The same for a gripper-frame picture ({"frame": true}: what a failure predictor saw).
extern const char* const kGripperFramePictureLegend;

// <figure class="decision KIND"> with the image (alt text = caption) and its caption; "" when
// src is empty. caption is plain text.
std::string DecisionFigure(const std::string& kind, const std::string& caption, const std::string& src);
std::string DecisionFigure(const Json& picture);

// section#s-pictures of a protocol report: per cell that has pictures, its labels as a heading
// (h3 id "pictures-<cell index>") and its figures. cells: metrics.cells; pictures: one array
// per cell in the same order (null or missing = none). "" when no cell has a picture. The
// gripper-frame legend is added when a picture has "frame": true.
std::string DecisionPicturesSection(const Json& cells, const Json& pictures);

}  // namespace irl::reports::html
