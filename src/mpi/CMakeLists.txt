# mpi: the sweep and the tuning spread over MPI ranks (-DSWARMNAV_MPI=ON; Debian's OpenMPI)
add_library(swarmnav_mpi mpi_sweep.cpp mpi_tune.cpp)
target_link_libraries(swarmnav_mpi PUBLIC swarmnav::experiment PRIVATE MPI::MPI_CXX swarmnav_warnings)
add_library(swarmnav::mpi ALIAS swarmnav_mpi)
