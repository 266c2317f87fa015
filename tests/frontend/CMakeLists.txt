# Frontend tests: dialects, diagnostics (line and column), reflection, uniform data, linking,
# optimization, and the `pipette compile` command (built here against the frontend alone).
add_executable(pipette_compile_cli compile_cli_main.cpp ${CMAKE_SOURCE_DIR}/pipeline/cli/compile_command.cpp)
target_link_libraries(pipette_compile_cli PRIVATE pipette_frontend)

file(GLOB FRONTEND_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
pipette_add_test(frontend_tests SOURCES ${FRONTEND_TEST_SOURCES} LIBS pipette_frontend)
target_compile_definitions(frontend_tests PRIVATE PIPETTE_COMPILE_CLI="$<TARGET_FILE:pipette_compile_cli>")
add_dependencies(frontend_tests pipette_compile_cli)
