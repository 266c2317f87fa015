# Benchmarks (never timed tests). pipette-bench needs Mesa's EGL for the llvmpipe anchor.
find_package(OpenGL COMPONENTS EGL)
if(OpenGL_EGL_FOUND)
  add_executable(pipette-bench pipette_bench.cpp llvmpipe_renderer.cpp allocation_counter.cpp)
  target_link_libraries(pipette-bench PRIVATE pipette_assets OpenGL::EGL CLI11::CLI11 nlohmann_json::nlohmann_json)
  target_compile_definitions(pipette-bench PRIVATE PIPETTE_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
else()
  message(STATUS "Mesa EGL not found: pipette-bench is not built (run scripts/setup.sh)")
endif()

add_executable(pipette-interp-bench interpreter_bench.cpp)
target_link_libraries(pipette-interp-bench PRIVATE pipette_frontend pipette_interpreter CLI11::CLI11)
target_compile_definitions(pipette-interp-bench PRIVATE PIPETTE_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

# The debugger's speed targets (docs/debugging.md, "Figures").
add_executable(pipette-debugger-bench debugger_bench.cpp)
target_link_libraries(pipette-debugger-bench PRIVATE pipette_debugger CLI11::CLI11)
