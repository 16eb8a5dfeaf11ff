# learn: Q tables, exploration, TD targets, the algorithm registry, Trainer<Env>, metrics
add_library(swarmnav_learn
  algorithm.cpp
  friend_q.cpp
  metrics.cpp
  pheromone.cpp
  swarm.cpp
  params.cpp)
target_link_libraries(swarmnav_learn PUBLIC swarmnav::core PRIVATE swarmnav_warnings)
add_library(swarmnav::learn ALIAS swarmnav_learn)
