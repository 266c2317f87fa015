pipette_add_test(interpreter_debug_tests
  SOURCES debug_fixture.cpp debug_info_test.cpp
  LIBS pipette_interpreter pipette_frontend)
