// parallel_for: jobs 0..count-1 over `threads` workers taking the next job as they finish;
// the first exception thrown by a job is rethrown once all workers have stopped
#pragma once

#include <cstddef>
#include <functional>

namespace swarmnav {

// threads <= 0 means every core
void parallel_for(std::size_t count, int threads, const std::function<void(std::size_t)>& job);

int resolve_threads(int threads);

}  // namespace swarmnav
