# pipette_debugger_repl: `pipette debug`'s terminal REPL over a debug session: the commands
# (gdb's names), the line reader (libedit in a terminal), the printing of what it shows.
# libedit is found without pkg-config: Debian's libedit-dev puts editline/readline.h and libedit.so
# on the default paths.
find_path(EDITLINE_INCLUDE_DIR editline/readline.h REQUIRED)
find_library(EDITLINE_LIBRARY edit REQUIRED)

file(GLOB REPL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(pipette_debugger_repl STATIC ${REPL_SOURCES})
target_include_directories(pipette_debugger_repl PRIVATE ${EDITLINE_INCLUDE_DIR})
target_link_libraries(pipette_debugger_repl PUBLIC pipette_debugger pipette_frontend PRIVATE ${EDITLINE_LIBRARY})
