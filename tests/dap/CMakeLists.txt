# `pipette dap` driven end to end by Microsoft's DAP client (@vscode/debugadapter-testsupport,
# pinned by package-lock.json and installed by scripts/setup.sh) under node:test.
find_program(NODE_EXECUTABLE node REQUIRED)
add_test(NAME dap_session_in_debug_client
  COMMAND ${NODE_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/dap_session.test.mjs $<TARGET_FILE:pipette>)
set_tests_properties(dap_session_in_debug_client PROPERTIES TIMEOUT 300)
