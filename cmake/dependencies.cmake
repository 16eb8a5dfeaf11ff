# The project's dependencies, all from Debian 12 packages (scripts/packages.txt).
# Physics and rendering targets arrive with their issues; their libraries are
# found now so that a machine missing one fails at configure time, not later.
find_package(PkgConfig REQUIRED)
find_package(Threads REQUIRED)

# Bullet, single precision: never define BT_USE_DOUBLE_PRECISION (a mismatch crashes)
pkg_check_modules(BULLET REQUIRED IMPORTED_TARGET bullet)
# OSMesa alone: linking libGL beside it turns every GL call into a no-op
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)

# URDF robot descriptions: urdfdom reads them (its pkg-config brings console_bridge), TinyXML
# (urdfdom's own XML parser) for the project's pass over the file before it
pkg_check_modules(URDFDOM REQUIRED IMPORTED_TARGET urdfdom)
pkg_check_modules(TINYXML REQUIRED IMPORTED_TARGET tinyxml)
# Highway: the lane trainer's one SIMD kernel, compiled per target and dispatched at run time
pkg_check_modules(HWY REQUIRED IMPORTED_TARGET libhwy)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(assimp REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 2.1 REQUIRED)
# GLPK solves the stage games of Foe-Q exactly (a small LP each); Debian ships no CMake config
find_path(GLPK_INCLUDE_DIR glpk.h REQUIRED)
find_library(GLPK_LIBRARY glpk REQUIRED)
add_library(glpk::glpk UNKNOWN IMPORTED)
set_target_properties(glpk::glpk PROPERTIES IMPORTED_LOCATION ${GLPK_LIBRARY} INTERFACE_INCLUDE_DIRECTORIES ${GLPK_INCLUDE_DIR})
if(SWARMNAV_PYTHON)
  # Debian's Python 3, the one python3-numpy and python3-pytest serve, even where another
  # python3 (pyenv, say) comes first on PATH; -DPython3_EXECUTABLE=... picks another
  if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python3_EXECUTABLE /usr/bin/python3)
  endif()
  find_package(Python3 3.9 REQUIRED COMPONENTS Interpreter Development.Module)
  find_package(pybind11 2.6 CONFIG REQUIRED)
endif()
if(SWARMNAV_MPI)
  find_package(MPI 3.0 REQUIRED COMPONENTS CXX)  # Debian: libopenmpi-dev, openmpi-bin
endif()
if(SWARMNAV_BUILD_TESTS)
  find_package(GTest REQUIRED)
endif()
if(SWARMNAV_BUILD_BENCH)
  find_package(benchmark REQUIRED)
endif()

foreach(flag IN LISTS BULLET_CFLAGS)
  if(flag MATCHES "BT_USE_DOUBLE_PRECISION")
    message(FATAL_ERROR "pkg-config bullet is the double-precision build; install libbullet-dev, not bullet-float64")
  endif()
endforeach()
message(STATUS "swarmnav deps: bullet ${BULLET_VERSION}, osmesa ${OSMESA_VERSION}, eigen ${Eigen3_VERSION}, assimp ${assimp_VERSION}")
