# Unit and end-to-end tests, mirroring the source folders. Each folder's CMakeLists adds its
# GoogleTest executables with pipette_add_test(); each test tree keeps its shared helpers in
# its own helpers/ folder.
include(GoogleTest)

function(pipette_add_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE PIPETTE_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

add_subdirectory(interpreter)
add_subdirectory(frontend)
add_subdirectory(pipeline)
add_subdirectory(fuzz)     # the fuzz targets' entries and the replay of their kept inputs
add_subdirectory(dap)      # `pipette dap` in Microsoft's DAP client (an npm project)
add_subdirectory(scripts)  # scripts/check-dependencies.sh and its own test
