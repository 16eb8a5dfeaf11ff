# cli: the swarmnav command
add_executable(swarmnav
  main.cpp
  run_command.cpp
  world_commands.cpp)
target_link_libraries(swarmnav PRIVATE swarmnav::experiment swarmnav::io CLI11::CLI11 swarmnav_warnings)
target_compile_definitions(swarmnav PRIVATE SWARMNAV_VERSION="${PROJECT_VERSION}")
