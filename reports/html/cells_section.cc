#include "reports/html/cells_section.h"

#include <map>
#include <set>
#include <vector>

#include "reports/html/page.h"
#include "reports/html/table.h"
#include "reports/svg_plot.h"

namespace irl::reports::html {

std::string CellsSection(const Json& cells) {
  if (!cells.is_array() || cells.empty()) return "";
  std::set<std::string> label_keys;
  std::set<std::string> value_keys;
  for (const Json& c : cells) {
    const Json& labels = At(c, "labels");
    if (labels.is_object()) {
      for (auto it = labels.begin(); it != labels.end(); ++it) label_keys.insert(it.key());
    }
    if (c.is_object()) {
      for (auto it = c.begin(); it != c.end(); ++it) {
        if (it.key() != "labels" && !it.value().is_structured()) value_keys.insert(it.key());
      }
    }
  }
  std::vector<std::string> headers;
  for (const auto& k : label_keys) headers.push_back(Escape(k));
  for (const auto& k : value_keys) headers.push_back("<code>" + Escape(k) + "</code>");
  Table table("cells", headers);
  for (const Json& c : cells) {
    Row r;
    for (const auto& k : label_keys) r.TdValue(At(At(c, "labels"), k));
    for (const auto& k : value_keys) r.TdValue(At(c, k));
    table.Add(r);
  }
  std::string s = SectionOpen("s-cells", "Protocol cells") + table.Html() + "\n";
  // The x axis: "demos" if present, else the first label numeric in every cell.
  std::string x_key;
  for (const std::string& k : label_keys) {
    bool numeric = true;
    for (const Json& c : cells) numeric = numeric && At(At(c, "labels"), k).is_number();
    if (numeric && (x_key.empty() || k == "demos")) x_key = k;
  }
  if (!x_key.empty()) {
    std::map<std::string, svg::Series> groups;  // by the other labels
    std::vector<std::string> order;
    for (const Json& c : cells) {
      std::string group;
      for (const std::string& k : label_keys) {
        if (k != x_key) group += (group.empty() ? "" : ", ") + Text(At(At(c, "labels"), k));
      }
      for (const char* metric : {"grasp_in_authorised_rate", "prohibited_contact_rate"}) {
        const auto y = Number(At(c, metric));
        if (!y) continue;
        const std::string short_name =
            std::string(metric) == "grasp_in_authorised_rate" ? "in authorised area" : "prohibited contact";
        const std::string name = (group.empty() ? "" : group + ": ") + short_name;
        if (!groups.count(name)) order.push_back(name), groups[name].name = name;
        groups[name].points.emplace_back(At(At(c, "labels"), x_key).get<double>(), *y);
      }
    }
    std::vector<svg::Series> series;
    for (const auto& n : order) series.push_back(groups[n]);
    svg::PlotOptions o;
    o.title = x_key == "demos" ? "Success vs number of demonstrations" : "Rates vs " + x_key;
    o.x_label = x_key == "demos" ? "demonstrations" : x_key;
    o.y_label = "rate";
    o.y_min = 0, o.y_max = 1;
    o.width = 560;
    o.height = 300;
    s += "<div class=\"plots\">" + PlotWithId(svg::LinePlot(series, o), "plot-cells") + "</div>\n";
  }
  return s + "</section>\n";
}

}  // namespace irl::reports::html
