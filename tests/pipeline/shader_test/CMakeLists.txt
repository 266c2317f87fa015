# The piglit .shader_test runner: parsing (every command, with lines) and runs of the cases in
# cases/ (pass, fail, skip, error).
pipette_add_test(shader_test_tests
  SOURCES shader_test_file_test.cpp shader_test_runner_test.cpp shader_test_format_test.cpp
  LIBS pipette_shader_test)

# The piglit conformance runs: every file of ../shared/conformance/piglit-suiteA.txt (GLSL 1.10-1.30,
# the bulk of piglit) and piglit-suiteB.txt (beyond 1.30: extensions, 1.40-4.60, linker tests that
# llvmpipe passes) against tests/conformance/piglit-suite*-expectations.txt; each fails on unexpected
# failures and unexpected passes. Needs Debian's piglit package (scripts/setup.sh installs it) for
# the test files themselves.
find_path(PIGLIT_ROOT tests/spec/glsl-1.10/execution
  PATHS /usr/lib/x86_64-linux-gnu/piglit /usr/lib/piglit /usr/local/lib/piglit NO_DEFAULT_PATH)
foreach(suite suiteA suiteB)
  set(list ${CMAKE_SOURCE_DIR}/../shared/conformance/piglit-${suite}.txt)
  if(EXISTS ${list} AND PIGLIT_ROOT)
    add_test(NAME piglit_${suite}
      COMMAND pipette shader-test --jobs 2 --allow-unchecked --list ${list} --piglit-root ${PIGLIT_ROOT}
              --expect ${CMAKE_SOURCE_DIR}/tests/conformance/piglit-${suite}-expectations.txt
              --results ${CMAKE_CURRENT_BINARY_DIR}/piglit-${suite}-results.tsv)
    set_tests_properties(piglit_${suite} PROPERTIES TIMEOUT 1200 LABELS conformance)
  else()
    message(STATUS "piglit_${suite} conformance test not added: needs ${list} and Debian's piglit")
  endif()
endforeach()
