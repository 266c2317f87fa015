# pipette_dap: the Debug Adapter Protocol server (`pipette dap`): framing, protocol objects,
# launch arguments, variables references and the request handlers, over the debug sessions of
# pipeline/debugger.
file(GLOB DAP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
find_package(nlohmann_json REQUIRED)
add_library(pipette_dap STATIC ${DAP_SOURCES})
target_link_libraries(pipette_dap PUBLIC pipette_debugger nlohmann_json::nlohmann_json)
