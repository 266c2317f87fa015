# Unit tests of the software rasterizer's stages, on hand-computed cases.
pipette_add_test(pipeline_state_test SOURCES state_test.cpp LIBS pipette_pipeline)
pipette_add_test(pipeline_framebuffer_test SOURCES framebuffer_test.cpp LIBS pipette_pipeline)
pipette_add_test(pipeline_image_io_test SOURCES image_io_test.cpp LIBS pipette_pipeline)
pipette_add_test(pipeline_mesh_test SOURCES mesh_test.cpp LIBS pipette_pipeline)
pipette_add_test(pipeline_clipper_test SOURCES clipper_test.cpp LIBS pipette_pipeline)
pipette_add_test(pipeline_rasterizer_test SOURCES rasterizer_test.cpp LIBS pipette_pipeline)
pipette_add_test(pipeline_interpolation_test SOURCES interpolation_test.cpp LIBS pipette_pipeline)
