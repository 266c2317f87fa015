# pipette_pipeline: the software rasterizer (vertex fetch ... output merger), image I/O, meshes.
file(GLOB PIPELINE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
if(PIPELINE_SOURCES)
  add_library(pipette_pipeline STATIC ${PIPELINE_SOURCES})
  target_link_libraries(pipette_pipeline PUBLIC pipette_interpreter pipette_frontend glm::glm PNG::PNG Threads::Threads)
endif()
add_subdirectory(cli)
