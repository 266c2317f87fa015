# pipette_assets: image and mesh readers and writers (PNG, JPEG, OBJ), texture loading and the
# procedural textures, on the engine's Framebuffer and Texture.
find_package(tinyobjloader REQUIRED)
file(GLOB ASSETS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(pipette_assets STATIC ${ASSETS_SOURCES})
target_link_libraries(pipette_assets PUBLIC pipette_pipeline)
target_link_libraries(pipette_assets PRIVATE PNG::PNG JPEG::JPEG tinyobjloader::tinyobjloader)
