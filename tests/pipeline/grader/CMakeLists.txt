# The grader's unit tests: metrics, assignment files, scoring, traces, the sandbox, and the
# example assignment graded end to end in every format.
pipette_add_test(grader_metrics_test SOURCES metrics_test.cpp LIBS pipette_grader)
pipette_add_test(grader_assignment_file_test SOURCES assignment_file_test.cpp LIBS pipette_grader)
pipette_add_test(grader_scoring_test SOURCES scoring_test.cpp trace_analysis_test.cpp LIBS pipette_grader)
pipette_add_test(grader_pixel_tracer_test SOURCES pixel_tracer_test.cpp LIBS pipette_grader)
pipette_add_test(grader_sandbox_test SOURCES sandbox_test.cpp LIBS pipette_grader)
pipette_add_test(grader_samples_test SOURCES grade_samples_test.cpp LIBS pipette_grader)
pipette_add_test(grader_batch_test SOURCES batch_test.cpp LIBS pipette_grader)

# The reports of the sample submissions, opened in Debian's headless Chromium through
# playwright-core (tests/browser, installed by scripts/setup.sh): every image decodes, and
# there are no console errors.
add_executable(grader_sample_reports sample_reports_main.cpp)
target_link_libraries(grader_sample_reports PRIVATE pipette_grader)
target_compile_definitions(grader_sample_reports PRIVATE PIPETTE_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
set(GRADER_REPORTS ${CMAKE_CURRENT_BINARY_DIR}/reports)
add_test(NAME grader_sample_reports COMMAND grader_sample_reports ${GRADER_REPORTS})
set_tests_properties(grader_sample_reports PROPERTIES FIXTURES_SETUP grader_reports)
find_program(NODE_EXECUTABLE node REQUIRED)
add_test(NAME grader_report_in_chromium
  COMMAND ${NODE_EXECUTABLE} ${CMAKE_SOURCE_DIR}/tests/browser/check_html.mjs --require-images ${GRADER_REPORTS}/with-images)
add_test(NAME grader_report_in_chromium_without_images
  COMMAND ${NODE_EXECUTABLE} ${CMAKE_SOURCE_DIR}/tests/browser/check_html.mjs ${GRADER_REPORTS}/others)
set_tests_properties(grader_report_in_chromium grader_report_in_chromium_without_images PROPERTIES
  FIXTURES_REQUIRED grader_reports TIMEOUT 300)
pipette_add_test(grader_explanation_test SOURCES explanation_test.cpp LIBS pipette_grader)

# The example's Gradescope scripts, as Gradescope runs them, under a scratch root.
add_test(NAME grader_gradescope_script
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/gradescope_script_test.sh $<TARGET_FILE:pipette> ${CMAKE_SOURCE_DIR})
