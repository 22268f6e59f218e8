add_executable(reports_tests grasp_metrics_test.cc expectation_test.cc trust_metrics_test.cc trust_intervals_test.cc seed_stats_test.cc)
target_link_libraries(reports_tests PRIVATE irl_reports GTest::gtest_main)
gtest_discover_tests(reports_tests)

# The JUnit writer of suites (reports/junit.h).
add_executable(reports_junit_tests junit_test.cc)
target_link_libraries(reports_junit_tests PRIVATE irl_reports GTest::gtest_main)
gtest_discover_tests(reports_junit_tests)

# The HTML pages (reports/html/: report.html of runs, suites and protocols, the replay page,
# their table builder), the timeline descriptions and the SVG plots.
add_executable(reports_html_tests svg_plot_test.cc timeline_description_test.cc html/table_test.cc
  html/episode_report_test.cc html/suite_report_test.cc html/protocol_report_test.cc html/replay_page_test.cc
  html/tau_histograms_test.cc html/bin_learning_section_test.cc)
target_link_libraries(reports_html_tests PRIVATE irl_reports GTest::gtest_main irl_test_paths)
gtest_discover_tests(reports_html_tests)

# Renders report pages from result.json files (for the browser test and by hand).
add_executable(render_report_fixture render_report_fixture.cc)
target_link_libraries(render_report_fixture PRIVATE irl_reports)

# Debian's python3 (python3-jsonschema is installed for it), not whatever python3 is first on PATH.
find_program(IRL_SYSTEM_PYTHON3 python3 HINTS /usr/bin)

# result.json of scenarios run for real and the crafted fixtures match
# reports/schema/result.schema.json; broken results are rejected. The default tier runs the
# smoke scenario and the prohibited-contact episode (the CI suite's results, interaction
# episodes included, are validated by scripts/test.sh); the full tier runs every scenario.
set(IRL_SCHEMA_ARGS
    --schema ${CMAKE_SOURCE_DIR}/reports/schema/result.schema.json
    --irlbench $<TARGET_FILE:irlbench>
    --also-run ${CMAKE_SOURCE_DIR}/tests/data/scenarios/e2e_grasp_prohibited_shaft.json
    --fixtures ${CMAKE_CURRENT_SOURCE_DIR}/../data/reports)
add_test(NAME reports_result_schema
  COMMAND ${IRL_SYSTEM_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/validate_results.py ${IRL_SCHEMA_ARGS}
    --scenarios ${CMAKE_SOURCE_DIR}/scenarios/smoke/pick_by_part.json
    --work ${CMAKE_CURRENT_BINARY_DIR}/schema_results)
set_tests_properties(reports_result_schema PROPERTIES TIMEOUT 300 COST 35)
add_test(NAME reports_result_schema_all_scenarios
  COMMAND ${IRL_SYSTEM_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/validate_results.py ${IRL_SCHEMA_ARGS}
    --scenarios ${CMAKE_SOURCE_DIR}/scenarios
    # The long active-learning scenario: `scripts/test.sh --full` runs it once, after this; its
    # development twin is run by hand while choosing the gate's settings.
    --skip ${CMAKE_SOURCE_DIR}/scenarios/active_learning/active_learning.json
    --skip ${CMAKE_SOURCE_DIR}/scenarios/active_learning/dev_active_learning.json
    --work ${CMAKE_CURRENT_BINARY_DIR}/schema_results_all)
set_tests_properties(reports_result_schema_all_scenarios PROPERTIES TIMEOUT 2400 LABELS "full")

# report.html and the replay page in headless chromium (DOM + screenshot); skipped (77) only
# when chromium is missing and CI is not set.
add_test(NAME reports_browser
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/browser_test.sh $<TARGET_FILE:irlbench>
    $<TARGET_FILE:render_report_fixture> ${CMAKE_SOURCE_DIR} ${IRL_SYSTEM_PYTHON3})
set_tests_properties(reports_browser PROPERTIES TIMEOUT 600 SKIP_RETURN_CODE 77 COST 50)
