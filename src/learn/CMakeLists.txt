# learn: Q tables, exploration, TD targets, the algorithm registry, Trainer<Env>, metrics
add_library(swarmnav_learn
  algorithm.cpp
  bimatrix_nash.cpp
  foe_q.cpp
  friend_q.cpp
  lane_step.cpp
  lane_trainer.cpp
  matrix_game.cpp
  bootstrap.cpp
  metrics.cpp
  pheromone.cpp
  pheromone_step.cpp
  swarm.cpp
  params.cpp)
target_link_libraries(swarmnav_learn PUBLIC swarmnav::core PRIVATE glpk::glpk PkgConfig::HWY swarmnav_warnings)
add_library(swarmnav::learn ALIAS swarmnav_learn)
# the lanes' kernel: GCC would turn its loops over the agents' lane arrays into memmove calls
set_source_files_properties(lane_step.cpp PROPERTIES COMPILE_OPTIONS "-fno-tree-loop-distribute-patterns")
