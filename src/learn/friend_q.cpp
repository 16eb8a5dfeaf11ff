#include "learn/friend_q.hpp"

#include <limits>

namespace swarmnav {

double max_joint(const double* row, JointMask mask) {
  double best = -std::numeric_limits<double>::infinity();
  for (int a = 0; a < kJointActions; ++a)
    if (mask.allows(a) && row[a] > best) best = row[a];
  return best;
}

int best_joint(const double* row, Rng* rng, JointMask mask) {
  const double best = max_joint(row, mask);
  int ties[kJointActions];
  std::uint32_t count = 0;
  for (int a = 0; a < kJointActions; ++a)
    if (mask.allows(a) && row[a] == best) ties[count++] = a;
  if (count == 0) return 0;  // a NaN row
  return rng && count > 1 ? ties[rng->below(count)] : ties[0];
}

}  // namespace swarmnav
