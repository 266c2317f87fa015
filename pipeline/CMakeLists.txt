# pipette_pipeline: the software rasterizer (vertex fetch ... output merger), image I/O, meshes.
file(GLOB PIPELINE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
find_package(tinyobjloader REQUIRED)
find_package(tomlplusplus REQUIRED)
find_package(JPEG REQUIRED)
if(PIPELINE_SOURCES)
  add_library(pipette_pipeline STATIC ${PIPELINE_SOURCES})
  target_link_libraries(pipette_pipeline PUBLIC pipette_interpreter pipette_frontend glm::glm PNG::PNG Threads::Threads)
  target_link_libraries(pipette_pipeline PRIVATE tinyobjloader::tinyobjloader tomlplusplus::tomlplusplus JPEG::JPEG)
  # The built-in demo's shaders are the examples themselves, embedded at build time
  # (example_shaders.hpp), so `pipette render` needs no files at run time.
  set(PIPETTE_EMBEDDED_SHADERS examples/flat.vert examples/flat.frag examples/gouraud.vert examples/gouraud.frag
      examples/phong.vert examples/phong.frag)
  list(TRANSFORM PIPETTE_EMBEDDED_SHADERS PREPEND ${CMAKE_SOURCE_DIR}/shaders/ OUTPUT_VARIABLE PIPETTE_EMBEDDED_PATHS)
  add_custom_command(
    OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/example_shaders_embedded.cpp
    COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_SOURCE_DIR}/shaders "-DFILES=${PIPETTE_EMBEDDED_SHADERS}"
            -DOUTPUT=${CMAKE_CURRENT_BINARY_DIR}/example_shaders_embedded.cpp -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_shaders.cmake
    DEPENDS ${PIPETTE_EMBEDDED_PATHS} ${CMAKE_CURRENT_SOURCE_DIR}/embed_shaders.cmake
    COMMENT "Embedding the example shaders for the built-in demo"
    VERBATIM)
  target_sources(pipette_pipeline PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/example_shaders_embedded.cpp)
endif()
add_subdirectory(shader_test)
add_subdirectory(cli)
