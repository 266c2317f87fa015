# pipette_interpreter: decodes SPIR-V into an immutable Module and runs it in lockstep
# batches. Knows nothing of glslang or of the pipeline.

# Opcode names for messages, generated from SPIRV-Headers' spirv.hpp.
find_file(SPIRV_HPP spirv/unified1/spirv.hpp REQUIRED)
file(STRINGS ${SPIRV_HPP} OPCODE_LINES REGEX "^    Op[A-Za-z0-9_]+ = [0-9]+,")
set(OPCODE_CASES "")
set(SEEN_OPCODES "")
foreach(line ${OPCODE_LINES})
  string(REGEX MATCH "Op[A-Za-z0-9_]+ = [0-9]+" pair "${line}")
  string(REGEX REPLACE "(Op[A-Za-z0-9_]+) = ([0-9]+)" "\\1;\\2" parts "${pair}")
  list(GET parts 0 op_name)
  list(GET parts 1 op_value)
  list(FIND SEEN_OPCODES ${op_value} seen)
  if(seen EQUAL -1 AND NOT op_name STREQUAL "OpMax")
    list(APPEND SEEN_OPCODES ${op_value})
    string(APPEND OPCODE_CASES "    case ${op_value}: return \"${op_name}\";\n")
  endif()
endforeach()
configure_file(opcode_names.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/opcode_names.cpp @ONLY)

file(GLOB INTERPRETER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/debug/*.cpp)
add_library(pipette_interpreter STATIC ${INTERPRETER_SOURCES} ${CMAKE_CURRENT_BINARY_DIR}/opcode_names.cpp)
# Handlers view the register file as float, int and uint words alike. Private: Batch hands
# the register file out as uint32_t words only, which its users convert with std::bit_cast.
target_compile_options(pipette_interpreter PRIVATE -fno-strict-aliasing)
# floor, ceil, trunc and round vectorize only when GCC may assume no floating-point traps
# (the interpreter never reads the exception flags); results are unchanged, IEEE either way.
target_compile_options(pipette_interpreter PRIVATE -fno-trapping-math)
# The debugger's values and traces are JSON (interpreter/debug/glsl_value.hpp).
find_package(nlohmann_json 3 REQUIRED)
target_link_libraries(pipette_interpreter PUBLIC Threads::Threads nlohmann_json::nlohmann_json)
# With AVX2, transcendental functions run 8 lanes a call in glibc's libmvec.
if(PIPETTE_AVX2)
  target_compile_definitions(pipette_interpreter PRIVATE PIPETTE_USE_LIBMVEC)
  target_link_libraries(pipette_interpreter PUBLIC mvec)
endif()
