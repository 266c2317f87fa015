# The `pipette` command-line tool on CLI11: main.cpp parses, one file per command runs.
file(GLOB CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(pipette ${CLI_SOURCES})
target_link_libraries(pipette PRIVATE pipette_debugger_repl pipette_scene pipette_shader_test pipette_grader pipette_dap
  pipette_frontend CLI11::CLI11)
