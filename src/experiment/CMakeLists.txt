# experiment: runs of learners on worlds, spread over threads, summarised
add_library(swarmnav_experiment
  calibration.cpp
  experiment.cpp
  figures.cpp
  parallel.cpp
  report.cpp
  report_tables.cpp
  sweep.cpp
  tuning.cpp
  validation.cpp)
target_link_libraries(swarmnav_experiment PUBLIC swarmnav::io swarmnav::learn swarmnav::tune swarmnav::physics swarmnav::render swarmnav::core Threads::Threads
  PRIVATE swarmnav_warnings)
add_library(swarmnav::experiment ALIAS swarmnav_experiment)
