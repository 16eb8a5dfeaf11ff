# tune: optimisers of parameters over a unit cube (GA, Firefly, random search) and the tuning
# loop; what is evaluated is the caller's (experiment/tuning runs the learners)
add_library(swarmnav_tune
  firefly.cpp
  genetic.cpp
  random_search.cpp
  search_space.cpp
  tuning.cpp)
target_link_libraries(swarmnav_tune PUBLIC swarmnav::core PRIVATE swarmnav_warnings)
add_library(swarmnav::tune ALIAS swarmnav_tune)
