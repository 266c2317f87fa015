# The piglit .shader_test runner: parsing (every command, with lines) and runs of the cases in
# cases/ (pass, fail, skip, error).
pipette_add_test(shader_test_tests
  SOURCES shader_test_file_test.cpp shader_test_runner_test.cpp
  LIBS pipette_shader_test)

# The piglit conformance run: every file of ../shared/conformance/piglit-suiteA.txt against
# tests/conformance/piglit-suiteA-expectations.txt (fails on unexpected failures and passes).
# Needs Debian's piglit package (scripts/setup.sh installs it) for the test files themselves.
set(PIGLIT_SUITE_A ${CMAKE_SOURCE_DIR}/../shared/conformance/piglit-suiteA.txt)
find_path(PIGLIT_ROOT tests/spec/glsl-1.10/execution
  PATHS /usr/lib/x86_64-linux-gnu/piglit /usr/lib/piglit /usr/local/lib/piglit NO_DEFAULT_PATH)
if(EXISTS ${PIGLIT_SUITE_A} AND PIGLIT_ROOT)
  add_test(NAME piglit_suiteA
    COMMAND pipette shader-test --jobs 2 --list ${PIGLIT_SUITE_A} --piglit-root ${PIGLIT_ROOT}
            --expect ${CMAKE_SOURCE_DIR}/tests/conformance/piglit-suiteA-expectations.txt
            --results ${CMAKE_CURRENT_BINARY_DIR}/piglit-suiteA-results.tsv)
  set_tests_properties(piglit_suiteA PROPERTIES TIMEOUT 1200 LABELS conformance)
else()
  message(STATUS "piglit_suiteA conformance test not added: needs ${PIGLIT_SUITE_A} and Debian's piglit")
endif()
