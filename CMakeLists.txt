# Pipette: GLSL shaders run on the CPU by a SPIR-V interpreter inside a software rasterizer.
cmake_minimum_required(VERSION 3.25)
project(Pipette VERSION 0.1 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()

# The interpreter's lane loops are written to be auto-vectorized; -O2 with
# tree-vectorize (or -O3) is what makes structure-of-arrays pay off.
add_compile_options(-Wall -Wextra -Wno-unused-parameter)
set(CMAKE_CXX_FLAGS_RELWITHDEBINFO "-O2 -g -ftree-vectorize -fno-math-errno")
set(CMAKE_CXX_FLAGS_RELEASE "-O3 -fno-math-errno")

# Wider vectors for the interpreter's lane loops when the build machine has them (the
# machine that builds Pipette is the one that runs it; a binary built elsewhere stays
# portable by turning this off).
include(CheckCXXSourceRuns)
set(CMAKE_REQUIRED_FLAGS "-mavx2 -mfma")
check_cxx_source_runs("
  #include <immintrin.h>
  int main() { __m256 a = _mm256_set1_ps(1.0f); a = _mm256_fmadd_ps(a, a, a);
               return _mm256_cvtss_f32(a) == 2.0f ? 0 : 1; }" PIPETTE_HOST_HAS_AVX2)
unset(CMAKE_REQUIRED_FLAGS)
option(PIPETTE_AVX2 "Build the interpreter's lane loops for AVX2 and FMA" ${PIPETTE_HOST_HAS_AVX2})
if(PIPETTE_AVX2)
  add_compile_options(-mavx2 -mfma)
endif()

find_package(glslang REQUIRED)
find_package(SPIRV-Tools REQUIRED)
find_package(SPIRV-Tools-opt REQUIRED)
find_package(glm REQUIRED)
find_package(PNG REQUIRED)
find_package(JPEG REQUIRED)
find_package(Threads REQUIRED)
find_package(GTest REQUIRED)
find_package(CLI11 CONFIG REQUIRED)         # the command lines of pipette and the benchmarks
find_package(nlohmann_json CONFIG REQUIRED)  # JSON output (pipette-bench)

# Includes are rooted at the repository root: #include "interpreter/module.hpp".
include_directories(${CMAKE_SOURCE_DIR})

add_subdirectory(interpreter)
add_subdirectory(frontend)
add_subdirectory(pipeline)
add_subdirectory(bench)

enable_testing()
add_subdirectory(tests)
