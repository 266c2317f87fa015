# pipette_pipeline: the software rasterizer (vertex fetch ... output merger), image I/O, meshes.
file(GLOB PIPELINE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
find_package(tinyobjloader REQUIRED)
if(PIPELINE_SOURCES)
  add_library(pipette_pipeline STATIC ${PIPELINE_SOURCES})
  target_link_libraries(pipette_pipeline PUBLIC pipette_interpreter pipette_frontend glm::glm PNG::PNG Threads::Threads)
  target_link_libraries(pipette_pipeline PRIVATE tinyobjloader::tinyobjloader)
endif()
add_subdirectory(cli)
