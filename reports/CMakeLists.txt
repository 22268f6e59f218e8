# irl_reports: metrics (defined once), threshold checks, report writers.
add_library(irl_reports STATIC
  grasp_metrics.cc
  expectation.cc
)
target_link_libraries(irl_reports PUBLIC nlohmann_json::nlohmann_json)
