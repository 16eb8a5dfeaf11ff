# io: JSON <-> worlds and experiment specs (errors name the field), robot models (JSON and
# URDF), result files, atomic writes
file(READ ${SWARMNAV_WORLDS_DIR}/case-1a.json SWARMNAV_DEFAULT_WORLD)
file(READ ${PROJECT_SOURCE_DIR}/models/turtlebot3-burger.json SWARMNAV_DEFAULT_ROBOT)
file(READ ${PROJECT_SOURCE_DIR}/models/turtlebot3-burger.urdf SWARMNAV_DEFAULT_ROBOT_URDF)
file(READ ${PROJECT_SOURCE_DIR}/experiments/claims.json SWARMNAV_THESIS_CLAIMS)
configure_file(embedded_world.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/embedded_world.cpp @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${SWARMNAV_WORLDS_DIR}/case-1a.json
  ${PROJECT_SOURCE_DIR}/models/turtlebot3-burger.json ${PROJECT_SOURCE_DIR}/models/turtlebot3-burger.urdf
  ${PROJECT_SOURCE_DIR}/experiments/claims.json)

add_library(swarmnav_io
  atomic_file.cpp
  output_dir.cpp
  curves_csv.cpp
  claims_json.cpp
  job_summary.cpp
  json_reader.cpp
  optimum_json.cpp
  results.cpp
  robot_json.cpp
  robot_urdf.cpp
  run_inputs.cpp
  urdf_check.cpp
  spec_json.cpp
  sweep_json.cpp
  transition_json.cpp
  tune_json.cpp
  validation.cpp
  world_json.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/embedded_world.cpp)
target_link_libraries(swarmnav_io PUBLIC swarmnav::learn swarmnav::tune nlohmann_json::nlohmann_json PRIVATE PkgConfig::URDFDOM
  PkgConfig::TINYXML swarmnav_warnings)
target_compile_definitions(swarmnav_io PRIVATE SWARMNAV_VERSION="${PROJECT_VERSION}")
add_library(swarmnav::io ALIAS swarmnav_io)

# poses.csv and scans.csv read back (the glTF export, render)
target_sources(swarmnav_io PRIVATE pose_trace_csv.cpp scan_trace_csv.cpp)
