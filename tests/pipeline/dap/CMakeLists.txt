# The DAP server's own pieces on in-memory streams: framing (malformed frames are skipped, never
# fatal), launch arguments (each mistake one message), and the server's answers to requests out
# of order or malformed. tests/dap drives the whole server with Microsoft's DAP client.
pipette_add_test(dap_framing_test SOURCES framing_test.cpp LIBS pipette_dap)
pipette_add_test(dap_launch_arguments_test SOURCES launch_arguments_test.cpp LIBS pipette_dap)
pipette_add_test(dap_server_test SOURCES server_test.cpp LIBS pipette_dap)
