# pipette_frontend: GLSL text -> validated SPIR-V words + diagnostics + reflection (glslang, SPIRV-Tools).
# Knows nothing of the interpreter or the pipeline.
file(GLOB FRONTEND_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(pipette_frontend STATIC ${FRONTEND_SOURCES})
target_include_directories(pipette_frontend PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(pipette_frontend
  PRIVATE glslang::glslang glslang::SPIRV glslang::glslang-default-resource-limits
          SPIRV-Tools-opt SPIRV-Tools-static Threads::Threads)
