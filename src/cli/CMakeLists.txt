# cli: the subcommands (a library, so that tests and other front ends can reuse them) and
# the swarmnav executable
add_library(swarmnav_cli
  calibrate_command.cpp
  export_command.cpp
  figures_output.cpp
  inputs.cpp
  interrupt.cpp
  render_command.cpp
  report_command.cpp
  run_command.cpp
  sweep_command.cpp
  validate_command.cpp
  world_commands.cpp)
target_link_libraries(swarmnav_cli PUBLIC swarmnav::experiment swarmnav::io CLI11::CLI11 PRIVATE swarmnav_warnings)
add_library(swarmnav::cli ALIAS swarmnav_cli)

add_executable(swarmnav main.cpp)
target_link_libraries(swarmnav PRIVATE swarmnav::cli swarmnav_warnings)
target_compile_definitions(swarmnav PRIVATE SWARMNAV_VERSION="${PROJECT_VERSION}")

