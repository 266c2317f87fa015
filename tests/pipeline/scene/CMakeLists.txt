# Render mode: the uniform feeder and attribute names, texture binding, scene-file parsing
# (valid and invalid, with lines).
file(GLOB SCENE_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
pipette_add_test(scene_tests SOURCES ${SCENE_TEST_SOURCES} LIBS pipette_scene)
