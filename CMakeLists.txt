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

# Sanitized builds, configured in a folder of their own. PIPETTE_SANITIZE: AddressSanitizer and
# UndefinedBehaviorSanitizer over everything, stopping at the first report (GCC or clang).
# PIPETTE_FUZZ (clang): the same plus libFuzzer's coverage instrumentation and the fuzz targets
# of tests/fuzz; build-fuzz is configured so, for scripts/fuzz.sh and scripts/test-sanitizers.sh.
option(PIPETTE_SANITIZE "Build everything with -fsanitize=address,undefined" OFF)
option(PIPETTE_FUZZ "Build the libFuzzer targets (clang; implies PIPETTE_SANITIZE)" OFF)
if(PIPETTE_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "PIPETTE_FUZZ needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++")
  endif()
  set(PIPETTE_SANITIZE ON)
  # Sized deallocation is C++14, but clang 14 leaves it off by default (GCC has it on), and
  # interpreter/cache_line_vector.hpp calls the sized, aligned operator delete.
  add_compile_options(-fsanitize=fuzzer-no-link -fsized-deallocation)
endif()
if(PIPETTE_SANITIZE)
  # No vptr check: it needs the typeinfo of every polymorphic class whose objects it checks,
  # and Debian builds glslang without RTTI, so the frontend's uses of glslang's classes
  # (TIntermTyped, TIntermAggregate, ...) fail to link with it ("undefined reference to
  # typeinfo for glslang::TIntermSymbol").
  set(PIPETTE_SANITIZER_FLAGS -fsanitize=address,undefined -fno-sanitize=vptr -fno-sanitize-recover=all
      -fno-omit-frame-pointer)
  # -O1 and line tables only (-g1): what the sanitizers need for exact stacks, and much quicker to
  # build and to run under their checks than -O2 with full debug information.
  set(CMAKE_CXX_FLAGS_RELWITHDEBINFO "-O1 -g1 -fno-math-errno")
  add_compile_options(${PIPETTE_SANITIZER_FLAGS})
  add_link_options(${PIPETTE_SANITIZER_FLAGS})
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
