#include "mpi/mpi_tune.hpp"

#include <mpi.h>

#include <algorithm>

#include "core/stop.hpp"
#include "experiment/parallel.hpp"

namespace swarmnav::mpi {

Spread spread_over_ranks(const Session& session, int threads) {
  return [rank = session.rank(), size = session.size(), threads](
             std::size_t count, std::size_t width, const std::function<std::vector<double>(std::size_t)>& job) {
    // the values, and one more entry: how many ranks were interrupted
    std::vector<double> values(count * width + 1, 0.0);
    std::vector<std::size_t> mine;
    for (std::size_t k = static_cast<std::size_t>(rank); k < count; k += static_cast<std::size_t>(size))
      mine.push_back(k);
    try {
      parallel_for(mine.size(), threads, [&](std::size_t i) {
        const std::vector<double> v = job(mine[i]);
        std::copy(v.begin(), v.end(), values.begin() + static_cast<std::ptrdiff_t>(mine[i] * width));
      });
    } catch (const Interrupted&) {
      values.back() = 1.0;
    }
    MPI_Allreduce(MPI_IN_PLACE, values.data(), static_cast<int>(values.size()), MPI_DOUBLE, MPI_SUM, MPI_COMM_WORLD);
    if (values.back() > 0.0) throw Interrupted();
    values.pop_back();
    return values;
  };
}

std::function<bool(bool)> agree_over_ranks(const Session&) {
  return [](bool passed) {
    int all = passed ? 1 : 0;
    MPI_Allreduce(MPI_IN_PLACE, &all, 1, MPI_INT, MPI_MIN, MPI_COMM_WORLD);
    return all == 1;
  };
}

}  // namespace swarmnav::mpi
