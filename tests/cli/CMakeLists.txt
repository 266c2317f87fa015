# `pipette render` tests: the uniform feeder and attribute names, scene-file parsing (valid and
# invalid, with lines), and the command itself run as a subprocess on the examples, checking
# the PNGs it writes (and the demo against tests/cli/golden/, refreshed with
# PIPETTE_UPDATE_GOLDEN=1).
file(GLOB CLI_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
pipette_add_test(cli_tests SOURCES ${CLI_TEST_SOURCES} LIBS pipette_pipeline)
target_compile_definitions(cli_tests PRIVATE PIPETTE_BINARY="$<TARGET_FILE:pipette>")
add_dependencies(cli_tests pipette)
