# Image and mesh I/O and texture loading: PNG round trips, OBJ files (valid and broken, with
# lines), generated shapes, JPEG and procedural textures.
file(GLOB ASSETS_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
pipette_add_test(assets_tests SOURCES ${ASSETS_TEST_SOURCES} LIBS pipette_assets JPEG::JPEG)
