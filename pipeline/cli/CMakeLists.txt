# The `pipette` command-line tool: main.cpp routes to one file per command.
file(GLOB CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(pipette ${CLI_SOURCES})
target_link_libraries(pipette PRIVATE pipette_scene pipette_shader_test pipette_frontend)
