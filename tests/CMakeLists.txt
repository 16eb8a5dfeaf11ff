# tests/<module>/<file>_test.cpp mirror src/<module>/<file>
include(GoogleTest)
set(SWARMNAV_TEST_ENV "SWARMNAV_BIN=$<TARGET_FILE:swarmnav>;SWARMNAV_WORLDS=${SWARMNAV_WORLDS_DIR}")
function(swarmnav_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE swarmnav::experiment GTest::gtest_main swarmnav_warnings)
  target_compile_definitions(${name} PRIVATE SWARMNAV_WORLDS_DIR="${SWARMNAV_WORLDS_DIR}"
    SWARMNAV_MODELS_DIR="${PROJECT_SOURCE_DIR}/models")
  gtest_discover_tests(${name} PROPERTIES ENVIRONMENT "${SWARMNAV_TEST_ENV}" DISCOVERY_TIMEOUT 60)
endfunction()

swarmnav_test(core_tests
  core/field_error_test.cpp
  core/grid_env_test.cpp
  core/q_iteration_test.cpp
  core/rng_test.cpp
  core/search_optimum_test.cpp
  core/shortest_path_test.cpp
  core/transition_model_test.cpp
  core/world_def_test.cpp)
swarmnav_test(learn_tests
  learn/bootstrap_test.cpp
  learn/cohesion_test.cpp
  learn/evaluate_test.cpp
  learn/exploration_test.cpp
  learn/friend_q_test.cpp
  learn/lane_trainer_test.cpp
  learn/foe_q_test.cpp
  learn/bimatrix_nash_test.cpp
  learn/nash_q_test.cpp
  learn/wolf_phc_test.cpp
  learn/loop_free_path_test.cpp
  learn/matrix_game_test.cpp
  learn/pheromone_test.cpp
  learn/swarm_test.cpp
  learn/metrics_test.cpp
  learn/observation_test.cpp
  learn/traces_test.cpp
  learn/params_test.cpp
  learn/trainer_test.cpp)
swarmnav_test(tune_tests
  tune/tuning_test.cpp)
target_link_libraries(tune_tests PRIVATE swarmnav::tune)
swarmnav_test(physics_tests
  physics/execution_test.cpp
  physics/lidar_test.cpp
  physics/physics_env_test.cpp
  physics/primitive_test.cpp
  physics/step_plan_test.cpp
  physics/wheel_contact_test.cpp)
target_link_libraries(physics_tests PRIVATE swarmnav::physics)

swarmnav_test(render_tests
  render/image_test.cpp
  render/canvas_test.cpp
  render/heat_map_test.cpp
  render/plot_test.cpp
  render/snapshot_test.cpp
  render/view3d_test.cpp)
swarmnav_test(io_tests
  io/robot_json_test.cpp
  io/robot_urdf_test.cpp
  io/world_json_test.cpp
  io/spec_json_test.cpp
  io/transition_json_test.cpp
  io/run_inputs_test.cpp
  io/curves_csv_test.cpp
  io/atomic_file_test.cpp
  io/output_dir_test.cpp
  io/claims_json_test.cpp
  io/tune_json_test.cpp)
swarmnav_test(experiment_tests
  experiment/calibration_test.cpp
  experiment/determinism_test.cpp
  experiment/experiment_test.cpp
  experiment/figures_test.cpp
  experiment/hybrid_test.cpp
  experiment/physics_training_test.cpp
  experiment/report_test.cpp
  experiment/sweep_test.cpp
  experiment/validation_test.cpp)
swarmnav_test(cli_tests
  cli/cli_test.cpp
  cli/hostile_input_test.cpp
  cli/hostile_text_test.cpp
  cli/interrupt_test.cpp
  cli/robot_drawing_test.cpp
  cli/robot_model_test.cpp
  cli/sweep_test.cpp
  cli/tune_test.cpp)
target_link_libraries(cli_tests PRIVATE swarmnav::cli)
add_dependencies(cli_tests swarmnav)

# the thesis worlds checked by an independent (Python) BFS and path count
add_test(NAME worlds_check COMMAND python3 ${PROJECT_SOURCE_DIR}/scripts/check_worlds.py ${SWARMNAV_WORLDS_DIR})

# every shipped run spec is accepted (sweep specs and claims: experiment/sweep_test.cpp)
file(GLOB SWARMNAV_SPECS ${PROJECT_SOURCE_DIR}/experiments/*.json)
foreach(spec IN LISTS SWARMNAV_SPECS)
  get_filename_component(stem ${spec} NAME_WE)
  file(READ ${spec} text)
  string(FIND "${text}" "\"worlds\"" sweep)
  string(FIND "${text}" "\"claims\"" claims)
  if(sweep EQUAL -1 AND claims EQUAL -1)
    add_test(NAME spec_${stem} COMMAND swarmnav run --spec ${spec} --runs 2 --attempts 20 --quiet
      --out ${CMAKE_CURRENT_BINARY_DIR}/spec_${stem})
  endif()
endforeach()

# the direction of dependence of docs/architecture.md "Modules and the direction of dependence" on every #include (header-only crossings too)
add_test(NAME layering_check COMMAND python3 ${PROJECT_SOURCE_DIR}/scripts/check_layering.py ${PROJECT_SOURCE_DIR}/src)
# and it can fail: a tree with one violation of each kind is reported
add_test(NAME layering_check_reports COMMAND python3 ${PROJECT_SOURCE_DIR}/scripts/check_layering.py
  ${CMAKE_CURRENT_SOURCE_DIR}/data/layering)
set_tests_properties(layering_check_reports PROPERTIES PASS_REGULAR_EXPRESSION
  "core may not include physics/arena.hpp.*experiment may not include io/robot_json.hpp.*2 violation")

# every relative link and cited heading of README.md, docs/*.md and bench/RESULTS.md resolves
add_test(NAME link_check COMMAND python3 ${PROJECT_SOURCE_DIR}/scripts/check_links.py)
# every citation in src, tests, bench and scripts names a docs/ page and heading that exist,
# and none names a document outside the repository
add_test(NAME reference_check COMMAND python3 ${PROJECT_SOURCE_DIR}/scripts/check_references.py)
# the sources keep the house style (.clang-format)
add_test(NAME format_check COMMAND ${PROJECT_SOURCE_DIR}/scripts/format --check)

# the glTF export: the exporter test re-imports with assimp
target_sources(render_tests PRIVATE render/gltf_export_test.cpp)
target_link_libraries(render_tests PRIVATE assimp::assimp)
target_sources(io_tests PRIVATE io/pose_trace_csv_test.cpp io/scan_trace_csv_test.cpp)

# the Python API (tests/python mirrors src/python/swarmnav): pytest on the system Python,
# the package imported from the build tree
if(SWARMNAV_PYTHON)
  add_test(NAME python_api COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${PROJECT_SOURCE_DIR}/tests/python)
  set_tests_properties(python_api PROPERTIES ENVIRONMENT
    "PYTHONPATH=${CMAKE_BINARY_DIR}/python;${SWARMNAV_TEST_ENV};PYTHONDONTWRITEBYTECODE=1")
endif()

# the MPI sweep (-DSWARMNAV_MPI=ON; scripts/test --mpi): mpirun drives the binary
if(SWARMNAV_MPI)
  swarmnav_test(mpi_tests mpi/mpi_sweep_test.cpp mpi/mpi_tune_test.cpp)
  add_dependencies(mpi_tests swarmnav)
  target_compile_definitions(mpi_tests PRIVATE SWARMNAV_MPIEXEC="${MPIEXEC_EXECUTABLE}")
endif()
