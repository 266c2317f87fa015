# The fuzz targets' entry functions (one library, the same in every build), the test that
# replays the kept inputs through them on the normal build, and with PIPETTE_FUZZ the libFuzzer
# executables pipette_fuzz_<target> and the SPIR-V seed writer (scripts/fuzz.sh drives them).
set(FUZZ_ENTRY_SOURCES fuzz_entries_assets.cpp fuzz_entries_scene.cpp fuzz_entries_shader_test.cpp fuzz_entries_shaders.cpp
    fuzz_targets.cpp scratch_directory.cpp)
add_library(pipette_fuzz_entries STATIC ${FUZZ_ENTRY_SOURCES})
target_link_libraries(pipette_fuzz_entries PUBLIC pipette_scene pipette_shader_test pipette_assets
                      pipette_frontend pipette_interpreter)

pipette_add_test(fuzz_regression_test SOURCES fuzz_regression_test.cpp LIBS pipette_fuzz_entries)

# Writes SPIR-V seeds (scripts/fuzz-seeds.sh; seeds/spirv_interpreter/ was made with it).
add_executable(pipette_spirv_seeds spirv_seeds.cpp)
target_link_libraries(pipette_spirv_seeds PRIVATE pipette_shader_test pipette_frontend)

if(NOT PIPETTE_FUZZ)
  return()
endif()

# One libFuzzer executable per target: pipette_fuzz_<name> ENTRY FILES... [LIBS ...]. The
# readers' targets compile just the sources their entry reaches instead of linking whole
# libraries, so that under the sanitizers they are ready in minutes, not after the whole tree.
function(pipette_add_fuzzer name entry)
  cmake_parse_arguments(F "" "" "SOURCES;LIBS" ${ARGN})
  list(TRANSFORM F_SOURCES PREPEND ${CMAKE_SOURCE_DIR}/)
  add_executable(pipette_fuzz_${name} fuzz_target_main.cpp scratch_directory.cpp ${F_SOURCES})
  target_compile_definitions(pipette_fuzz_${name} PRIVATE PIPETTE_FUZZ_ENTRY=${entry})
  target_link_libraries(pipette_fuzz_${name} PRIVATE ${F_LIBS})
  target_link_options(pipette_fuzz_${name} PRIVATE -fsanitize=fuzzer)
endfunction()

find_package(tinyobjloader REQUIRED)
find_package(tomlplusplus REQUIRED)
set(FUZZ_IMAGE_SOURCES pipeline/assets/image_io.cpp pipeline/framebuffer.cpp)
pipette_add_fuzzer(obj_reader fuzzObjReader
  SOURCES tests/fuzz/fuzz_entries_assets.cpp pipeline/assets/mesh.cpp pipeline/assets/mesh_shapes.cpp
          pipeline/assets/jpeg_reader.cpp ${FUZZ_IMAGE_SOURCES}
  LIBS tinyobjloader::tinyobjloader PNG::PNG JPEG::JPEG glm::glm)
pipette_add_fuzzer(png_reader fuzzPngReader
  SOURCES tests/fuzz/fuzz_entries_assets.cpp pipeline/assets/mesh.cpp pipeline/assets/mesh_shapes.cpp
          pipeline/assets/jpeg_reader.cpp ${FUZZ_IMAGE_SOURCES}
  LIBS tinyobjloader::tinyobjloader PNG::PNG JPEG::JPEG glm::glm)
pipette_add_fuzzer(jpeg_reader fuzzJpegReader
  SOURCES tests/fuzz/fuzz_entries_assets.cpp pipeline/assets/mesh.cpp pipeline/assets/mesh_shapes.cpp
          pipeline/assets/jpeg_reader.cpp ${FUZZ_IMAGE_SOURCES}
  LIBS tinyobjloader::tinyobjloader PNG::PNG JPEG::JPEG glm::glm)
pipette_add_fuzzer(shader_test_parser fuzzShaderTestParser
  SOURCES tests/fuzz/fuzz_entries_shader_test.cpp pipeline/shader_test/shader_test_file.cpp
          pipeline/shader_test/test_command.cpp pipeline/shader_test/requirements.cpp)
pipette_add_fuzzer(scene_parser fuzzSceneParser
  SOURCES tests/fuzz/fuzz_entries_scene.cpp LIBS pipette_scene pipette_shader_test)
pipette_add_fuzzer(glsl_frontend fuzzGlslFrontend
  SOURCES tests/fuzz/fuzz_entries_shaders.cpp LIBS pipette_frontend pipette_interpreter)
pipette_add_fuzzer(spirv_interpreter fuzzSpirvInterpreter
  SOURCES tests/fuzz/fuzz_entries_shaders.cpp LIBS pipette_frontend pipette_interpreter)
