# pipette_grader: assignments, image metrics, scoring, platform outputs, the HTML report,
# batch grading. Sits on the scene renderer, the .shader_test runner and the engine.
file(GLOB GRADER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
find_package(nlohmann_json REQUIRED)
find_package(tomlplusplus REQUIRED)
add_library(pipette_grader STATIC ${GRADER_SOURCES})
target_link_libraries(pipette_grader PUBLIC pipette_scene pipette_shader_test pipette_assets pipette_debugger nlohmann_json::nlohmann_json)
target_link_libraries(pipette_grader PRIVATE tomlplusplus::tomlplusplus PNG::PNG)
