// what the optimisers share: points drawn in the unit cube, kept inside it, and ranked
#pragma once

#include <algorithm>

#include "tune/optimizer.hpp"

namespace swarmnav::tune {

inline Point uniform_point(Rng& rng, int dimension) {
  Point x(static_cast<std::size_t>(dimension));
  for (double& u : x) u = rng.uniform01();
  return x;
}

inline void clamp_to_cube(Point& x) {
  for (double& u : x) u = std::clamp(u, 0.0, 1.0);
}

struct Scored {
  Point x;
  double value = 0.0;
};

// lowest value first; equal values keep their order (the same ranking on every machine)
inline void sort_best_first(std::vector<Scored>& members) {
  std::stable_sort(members.begin(), members.end(), [](const Scored& a, const Scored& b) { return a.value < b.value; });
}

}  // namespace swarmnav::tune
