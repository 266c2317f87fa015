# The `pipette` tool run as a subprocess: `pipette compile` (exit codes, diagnostics, --disasm,
# --reflect), `pipette render` on the examples, checking the PNGs it writes (and the demo
# against tests/pipeline/cli/golden/, refreshed with PIPETTE_UPDATE_GOLDEN=1), and `pipette
# debug` in scripted sessions (the values it prints formatted as pipette_interpreter does).
file(GLOB CLI_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
pipette_add_test(cli_tests SOURCES ${CLI_TEST_SOURCES} LIBS pipette_assets pipette_interpreter)
target_compile_definitions(cli_tests PRIVATE PIPETTE_BINARY="$<TARGET_FILE:pipette>")
add_dependencies(cli_tests pipette)
