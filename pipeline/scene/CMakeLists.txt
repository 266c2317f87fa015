# pipette_scene: render mode. Scene files, uniform and attribute feeding, texture binding, the
# Shadertoy and Book-of-Shaders wrapper, the built-in demo and the teaching views.
find_package(tomlplusplus REQUIRED)
file(GLOB SCENE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(pipette_scene STATIC ${SCENE_SOURCES})
target_link_libraries(pipette_scene PUBLIC pipette_assets pipette_pipeline pipette_frontend)
target_link_libraries(pipette_scene PRIVATE tomlplusplus::tomlplusplus)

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
target_sources(pipette_scene PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/example_shaders_embedded.cpp)
