# python: the swarmnav Python package, swarmnav._core (pybind11) beside the pure-Python
# wrappers of swarmnav/, laid out in <build>/python/swarmnav so that PYTHONPATH=<build>/python
# imports it from the build tree; `cmake --install` copies it into the Python's site directory
add_library(swarmnav_python_envs STATIC cell_env.cpp vector_env.cpp)
target_include_directories(swarmnav_python_envs PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(swarmnav_python_envs PUBLIC swarmnav::experiment swarmnav::render PRIVATE swarmnav_warnings)

pybind11_add_module(swarmnav_python MODULE module.cpp)
target_link_libraries(swarmnav_python PRIVATE swarmnav_python_envs swarmnav_warnings)
set(package_dir ${CMAKE_BINARY_DIR}/python/swarmnav)
set_target_properties(swarmnav_python PROPERTIES OUTPUT_NAME _core LIBRARY_OUTPUT_DIRECTORY ${package_dir})

# the pure-Python half, copied beside the module on every build
file(GLOB python_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/swarmnav/*.py)
foreach(source IN LISTS python_sources)
  get_filename_component(name ${source} NAME)
  configure_file(${source} ${package_dir}/${name} COPYONLY)
endforeach()

# the site directory of the Python found (Debian: lib/python3.11/dist-packages under the prefix)
set(SWARMNAV_PYTHON_INSTALL_DIR "lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/dist-packages"
    CACHE STRING "where cmake --install puts the swarmnav package, relative to the prefix")
install(TARGETS swarmnav_python LIBRARY DESTINATION ${SWARMNAV_PYTHON_INSTALL_DIR}/swarmnav COMPONENT python)
install(FILES ${python_sources} DESTINATION ${SWARMNAV_PYTHON_INSTALL_DIR}/swarmnav COMPONENT python)
