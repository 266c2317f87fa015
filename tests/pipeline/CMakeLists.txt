# Unit tests of the engine's stages, on hand-computed cases, and of the renderer end to end;
# then the folders above the engine, each in its own mirror.
pipette_add_test(pipeline_state_test SOURCES state_test.cpp LIBS pipette_pipeline)
pipette_add_test(pipeline_framebuffer_test SOURCES framebuffer_test.cpp LIBS pipette_pipeline)
pipette_add_test(pipeline_clipper_test SOURCES clipper_test.cpp LIBS pipette_pipeline)
pipette_add_test(pipeline_rasterizer_test SOURCES rasterizer_test.cpp LIBS pipette_pipeline)
pipette_add_test(pipeline_interpolation_test SOURCES interpolation_test.cpp LIBS pipette_pipeline)
pipette_add_test(pipeline_output_merger_test SOURCES output_merger_test.cpp LIBS pipette_pipeline)
pipette_add_test(pipeline_vertex_stage_test SOURCES vertex_stage_test.cpp LIBS pipette_pipeline SPIRV-Tools-static)
pipette_add_test(pipeline_texture_test SOURCES texture_test.cpp LIBS pipette_pipeline)
# The renderer's tests draw meshes made by assets/ (a UV sphere).
pipette_add_test(pipeline_renderer_test SOURCES renderer_test.cpp LIBS pipette_pipeline pipette_assets)
pipette_add_test(pipeline_renderer_texturing_test SOURCES renderer_texturing_test.cpp LIBS pipette_pipeline)

# Malformed SPIR-V (tests/inputs/hostile/*.spv) through the C++ API: the file check and the decoder.
pipette_add_test(pipeline_malformed_spirv_test SOURCES malformed_spirv_test.cpp LIBS pipette_pipeline)
add_subdirectory(assets)
add_subdirectory(scene)
add_subdirectory(shader_test)
add_subdirectory(debugger)
add_subdirectory(grader)
add_subdirectory(debugger/repl)  # the REPL's own pieces; tests/pipeline/debugger is the core's
add_subdirectory(dap)
add_subdirectory(cli)
