#include "learn/friend_q.hpp"

namespace swarmnav {

int best_joint(const double* row, Rng* rng) {
  double best = row[0];
  for (int a = 1; a < kJointActions; ++a) best = row[a] > best ? row[a] : best;
  int ties[kJointActions];
  std::uint32_t count = 0;
  for (int a = 0; a < kJointActions; ++a)
    if (row[a] == best) ties[count++] = a;
  if (count == 0) return 0;  // a NaN row
  return rng && count > 1 ? ties[rng->below(count)] : ties[0];
}

}  // namespace swarmnav
