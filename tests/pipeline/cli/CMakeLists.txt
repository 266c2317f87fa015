# The `pipette` tool run as a subprocess: `pipette compile` (exit codes, diagnostics, --disasm,
# --reflect) and `pipette render` on the examples, checking the PNGs it writes (and the demo
# against tests/pipeline/cli/golden/, refreshed with PIPETTE_UPDATE_GOLDEN=1).
file(GLOB CLI_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
pipette_add_test(cli_tests SOURCES ${CLI_TEST_SOURCES} LIBS pipette_assets)
target_compile_definitions(cli_tests PRIVATE PIPETTE_BINARY="$<TARGET_FILE:pipette>")
add_dependencies(cli_tests pipette)
