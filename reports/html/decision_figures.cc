#include "reports/html/decision_figures.h"

#include "reports/html/page.h"

namespace irl::reports::html {

const char* const kDecisionPictureLegend =
    "Each picture: the shape I the network saw (object light grey) with the chosen grasp; the label map L of a "
    "demonstration it learned from (authorised green, prohibited red, its shape grey); the predicted map G (-1 red, 0 white, "
    "+1 green; table dimmed) with the grasp. Blue: the grasp pixel (cross) and the jaw-closing line; yellow: the two "
    "pads' first-contact patches, when the grasp rule computes them. For the reader only: no verdict uses them.";

const char* const kGripperFramePictureLegend =
    "Each gripper-frame picture: what the failure predictor saw, 120 mm square in 3 mm cells rotated to the closing "
    "direction (left to right) and centred on the grasp: shape (object light grey), map G on the object, height "
    "above the table (black = the table, white = the highest point in the frame, given in the caption), the pads' first-contact footprints (yellow) over the object; the "
    "caption gives the executed outcome and every method's \xCF\x84.";

std::string DecisionFigure(const Json& picture) {
  return DecisionFigure(Str(At(picture, "kind"), "decision"), Str(At(picture, "caption")), Str(At(picture, "src")));
}

std::string DecisionFigure(const std::string& kind, const std::string& caption, const std::string& src) {
  if (src.empty()) return "";
  return "<figure class=\"decision " + Escape(Slug(kind)) +
         "\" style=\"margin: 4px 0\"><img src=\"" + Escape(src) + "\" alt=\"" + Escape(caption) +
         "\" style=\"image-rendering: pixelated; max-width: 100%\"><figcaption>" + Escape(caption) +
         "</figcaption></figure>";
}

std::string DecisionPicturesSection(const Json& cells, const Json& pictures) {
  if (!pictures.is_array()) return "";
  std::string body;
  bool frames = false;
  for (std::size_t k = 0; k < pictures.size(); ++k) {
    if (!pictures[k].is_array()) continue;
    std::string figures;
    for (const Json& p : pictures[k]) figures += DecisionFigure(p), frames = frames || IsTrue(At(p, "frame"));
    if (figures.empty()) continue;
    std::string label;
    const Json& labels = At(cells.is_array() && k < cells.size() ? cells[k] : Null(), "labels");
    if (labels.is_object()) {
      for (auto it = labels.begin(); it != labels.end(); ++it) label += (label.empty() ? "" : " ") + Text(it.value());
    }
    body += "<h3 id=\"pictures-" + std::to_string(k) + "\">" + Escape(label.empty() ? "cell " + std::to_string(k) : label) +
            "</h3>\n<div class=\"plots\">" + figures + "</div>\n";
  }
  if (body.empty()) return "";
  return SectionOpen("s-pictures", "Decisions pictured") + "<p class=\"muted\">" + Escape(kDecisionPictureLegend) +
         "</p>\n" +
         (frames ? "<p class=\"muted\">" + Escape(kGripperFramePictureLegend) + "</p>\n" : std::string()) + body +
         "</section>\n";
}

}  // namespace irl::reports::html
