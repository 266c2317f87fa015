# The debugger's core: the debug zoo (one capture per interpreter feature, checked against a
# plain render and the host's arithmetic), sessions (stepping both ways, breakpoints, history,
# lanes), the trace JSON, and the fragment list of a pixel.
file(GLOB DEBUGGER_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
pipette_add_test(debugger_tests SOURCES ${DEBUGGER_TEST_SOURCES} LIBS pipette_debugger)
