# pipette_shader_test: piglit .shader_test files parsed and run on the engine.
file(GLOB SHADER_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(pipette_shader_test STATIC ${SHADER_TEST_SOURCES})
target_link_libraries(pipette_shader_test PUBLIC pipette_assets pipette_pipeline)
