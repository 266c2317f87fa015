# pipette_pipeline: the engine, DrawCall -> Framebuffer (vertex fetch ... output merger, texture
# sampling, the worker pool). It knows none of the folders below it.
file(GLOB PIPELINE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(pipette_pipeline STATIC ${PIPELINE_SOURCES})
target_link_libraries(pipette_pipeline PUBLIC pipette_interpreter pipette_frontend glm::glm Threads::Threads)

add_subdirectory(assets)
add_subdirectory(shader_test)
add_subdirectory(scene)
add_subdirectory(debugger)
add_subdirectory(grader)
add_subdirectory(cli)
