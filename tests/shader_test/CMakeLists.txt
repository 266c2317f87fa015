pipette_add_test(shader_test_tests
  SOURCES shader_test_file_test.cpp
  LIBS pipette_shader_test)
