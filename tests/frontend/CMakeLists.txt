# Frontend tests: dialects, diagnostics (line and column), reflection, uniform data, linking,
# optimization, the as-written check, and the accept/reject corpus judged against Mesa.
file(GLOB FRONTEND_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
pipette_add_test(frontend_tests SOURCES ${FRONTEND_TEST_SOURCES} LIBS pipette_frontend)

# The Mesa reference for the accept/reject corpus (tests/frontend/corpus): mesa_compile compiles
# and links with llvmpipe on an EGL surfaceless display.
find_package(OpenGL COMPONENTS EGL)
if(OpenGL_EGL_FOUND)
  add_executable(mesa_compile mesa_compile.cpp)
  target_link_libraries(mesa_compile PRIVATE pipette_frontend OpenGL::EGL)
  target_compile_definitions(frontend_tests PRIVATE PIPETTE_MESA_COMPILE="$<TARGET_FILE:mesa_compile>")
  add_dependencies(frontend_tests mesa_compile)
else()
  # The corpus test then fails, saying why: Mesa is the reference, not an option.
  message(WARNING "Mesa EGL not found: the corpus test will fail (run scripts/setup.sh)")
  target_compile_definitions(frontend_tests PRIVATE PIPETTE_MESA_COMPILE="")
endif()

# No false warnings on piglit suiteA's shaders (the list beside the repository, Debian's piglit):
# its own executable, since it compiles some 9,000 shaders.
set(PIGLIT_SUITE_A ${CMAKE_SOURCE_DIR}/../shared/conformance/piglit-suiteA.txt)
find_path(PIGLIT_ROOT tests/spec/glsl-1.10/execution
  PATHS /usr/lib/x86_64-linux-gnu/piglit /usr/lib/piglit /usr/local/lib/piglit NO_DEFAULT_PATH)
if(EXISTS ${PIGLIT_SUITE_A} AND PIGLIT_ROOT)
  pipette_add_test(frontend_suiteA_warnings SOURCES suite_a_warnings.cpp LIBS pipette_frontend)
  target_compile_definitions(frontend_suiteA_warnings PRIVATE PIPETTE_SUITE_A_LIST="${PIGLIT_SUITE_A}"
                             PIPETTE_PIGLIT_ROOT="${PIGLIT_ROOT}")
else()
  message(WARNING "frontend_suiteA_warnings not built: needs ${PIGLIT_SUITE_A} and Debian's piglit (scripts/setup.sh)")
endif()
