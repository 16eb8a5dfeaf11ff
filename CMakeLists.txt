cmake_minimum_required(VERSION 3.25)
project(swarmnav VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "build type" FORCE)
endif()

option(SWARMNAV_WERROR "treat warnings as errors" OFF)
option(SWARMNAV_BUILD_TESTS "build the GoogleTest suite" ON)
option(SWARMNAV_BUILD_BENCH "build the Google Benchmark programs" ON)
set(SWARMNAV_SANITIZE "" CACHE STRING "instrument every target: address (ASan + UBSan) or thread (TSan)")
set_property(CACHE SWARMNAV_SANITIZE PROPERTY STRINGS "" address thread)
option(SWARMNAV_FUZZ "build the libFuzzer targets (clang only; tests/fuzz)" OFF)
option(SWARMNAV_PYTHON "build the Python module (pybind11, src/python)" ON)
option(SWARMNAV_MPI "build the MPI sweep (OpenMPI, src/mpi): mpirun -np N swarmnav sweep ..." OFF)
# the module is a shared object that links the static libraries: they are built with -fPIC
if(SWARMNAV_PYTHON)
  set(CMAKE_POSITION_INDEPENDENT_CODE ON)
endif()

# every dependency of the project is found here, once (DESIGN §2)
include(cmake/dependencies.cmake)

# the same bytes on every machine: no fused multiply-add contraction (-march or aarch64 would
# otherwise fuse a + b*c differently and break exact ties between Q values)
add_compile_options(-ffp-contract=off)

# sanitizers for the whole build (scripts/test --sanitize); suppressions in tests/sanitizers/
include(cmake/sanitizers.cmake)

# warnings for our own targets only
add_library(swarmnav_warnings INTERFACE)
target_compile_options(swarmnav_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
  -Wno-sign-conversion $<$<BOOL:${SWARMNAV_WERROR}>:-Werror>)

set(SWARMNAV_WORLDS_DIR ${CMAKE_CURRENT_SOURCE_DIR}/worlds)

add_subdirectory(src/core)
add_subdirectory(src/learn)
add_subdirectory(src/tune)
add_subdirectory(src/physics)
add_subdirectory(src/render)
add_subdirectory(src/io)
add_subdirectory(src/experiment)
if(SWARMNAV_MPI)
  add_subdirectory(src/mpi)
endif()
add_subdirectory(src/cli)
if(SWARMNAV_PYTHON)
  add_subdirectory(src/python)
endif()

if(SWARMNAV_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(SWARMNAV_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(SWARMNAV_FUZZ OR SWARMNAV_BUILD_TESTS)
  add_subdirectory(tests/fuzz)
endif()
