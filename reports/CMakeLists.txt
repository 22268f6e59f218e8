# irl_reports: metrics (defined once), threshold checks, report writers.
add_library(irl_reports STATIC
  grasp_metrics.cc
  trust_metrics.cc
  trust_intervals.cc
  seed_stats.cc
  expectation.cc
  svg_plot.cc
  timeline_description.cc
  junit.cc
  metric_definitions.cc
  html/json_fields.cc
  html/page.cc
  html/table.cc
  html/metric_tables.cc
  html/cells_section.cc
  html/decision_figures.cc
  html/trust_section.cc
  html/tau_histograms.cc
  html/decisions_section.cc
  html/mistakes_section.cc
  html/episode_report.cc
  html/suite_report.cc
  html/bin_learning_section.cc
  html/protocol_report.cc
  html/replay_page.cc
)
target_link_libraries(irl_reports PUBLIC nlohmann_json::nlohmann_json)
