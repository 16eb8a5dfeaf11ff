# cli: the subcommands (a library, so that tests and other front ends can reuse them) and
# the swarmnav executable
add_library(swarmnav_cli
  calibrate_command.cpp
  export_command.cpp
  figures_output.cpp
  inputs.cpp
  lane_option.cpp
  interrupt.cpp
  render_command.cpp
  robot_drawing.cpp
  report_command.cpp
  run_command.cpp
  sweep_command.cpp
  sweep_progress.cpp
  tune_command.cpp
  validate_command.cpp
  world_commands.cpp)
target_link_libraries(swarmnav_cli PUBLIC swarmnav::experiment swarmnav::io CLI11::CLI11 PRIVATE swarmnav_warnings)
add_library(swarmnav::cli ALIAS swarmnav_cli)
# the MPI build: `sweep` spreads its jobs over the ranks when mpirun or srun started it
if(SWARMNAV_MPI)
  target_sources(swarmnav_cli PRIVATE sweep_mpi_command.cpp)
  target_link_libraries(swarmnav_cli PUBLIC swarmnav::mpi)
  target_compile_definitions(swarmnav_cli PRIVATE SWARMNAV_WITH_MPI)
endif()

add_executable(swarmnav main.cpp)
target_link_libraries(swarmnav PRIVATE swarmnav::cli swarmnav_warnings)
target_compile_definitions(swarmnav PRIVATE SWARMNAV_VERSION="${PROJECT_VERSION}")

