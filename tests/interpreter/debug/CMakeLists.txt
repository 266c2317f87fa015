pipette_add_test(interpreter_debug_tests
  SOURCES ../helpers/glsl_program.cpp debug_fixture.cpp debug_info_test.cpp trace_recorder_test.cpp glsl_value_test.cpp
          expression_test.cpp
  LIBS pipette_interpreter pipette_frontend)
