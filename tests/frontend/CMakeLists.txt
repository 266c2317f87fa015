# Frontend tests: dialects, diagnostics (line and column), reflection, uniform data, linking,
# optimization.
file(GLOB FRONTEND_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
pipette_add_test(frontend_tests SOURCES ${FRONTEND_TEST_SOURCES} LIBS pipette_frontend)
