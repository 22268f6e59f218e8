# irl_reports: metrics (defined once), threshold checks, report writers.
add_library(irl_reports STATIC
  grasp_metrics.cc
  trust_metrics.cc
  expectation.cc
  svg_plot.cc
  html_report.cc
  replay_html.cc
  junit.cc
  metric_definitions.cc
)
target_link_libraries(irl_reports PUBLIC nlohmann_json::nlohmann_json)
