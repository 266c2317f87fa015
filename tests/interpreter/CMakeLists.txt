pipette_add_test(interpreter_tests
  SOURCES helpers/spirv_fixture.cpp arithmetic_test.cpp control_flow_test.cpp memory_test.cpp
          glsl_std450_test.cpp module_test.cpp debug_hook_test.cpp
  LIBS pipette_interpreter SPIRV-Tools-static)

# GLSL compiled by the frontend and run by the interpreter, compared with GLM on the host.
pipette_add_test(interpreter_glsl_tests
  SOURCES helpers/glsl_program.cpp glsl_end_to_end_test.cpp sampler_structs_test.cpp decode_calls_test.cpp
  LIBS pipette_interpreter pipette_frontend glm::glm)

# The debugger's engine side: the debug side table, the trace recorder, values, expressions.
add_subdirectory(debug)
