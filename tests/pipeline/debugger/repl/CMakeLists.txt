# The REPL's own pieces (the command words, `break`'s arguments, the source listing); the
# scripted sessions of the real `pipette debug` are in tests/pipeline/cli.
pipette_add_test(debugger_repl_command_line_test SOURCES command_line_test.cpp LIBS pipette_debugger_repl)
pipette_add_test(debugger_repl_source_view_test SOURCES source_view_test.cpp LIBS pipette_debugger_repl)
