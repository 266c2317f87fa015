# pipette_debugger: from render's inputs (or a .shader_test) and a pixel or vertex to a Capture
# of that invocation's recorded execution; the DebugSession the REPL and DAP server share; the
# --trace JSON. Built on the engine's debug side (interpreter/debug/).
file(GLOB DEBUGGER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(pipette_debugger STATIC ${DEBUGGER_SOURCES})
target_link_libraries(pipette_debugger PUBLIC pipette_pipeline pipette_scene pipette_shader_test pipette_frontend)

# The terminal REPL (`pipette debug`) builds on this library, in its own folder.
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/repl/CMakeLists.txt)
  add_subdirectory(repl)
endif()
