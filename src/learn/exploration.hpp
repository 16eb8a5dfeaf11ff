// exploration: epsilon-greedy (thesis 3.22) and Boltzmann (3.23) action selection.
// While learning, ties between greedy actions are broken at random from the agent's stream,
// so an untrained table does not walk into the same wall first every time.
#pragma once

#include <cmath>
#include <cstdint>

#include "core/action_mask.hpp"
#include "core/rng.hpp"
#include "learn/params.hpp"
#include "learn/q_table.hpp"

namespace swarmnav {

// the exploration setting of one attempt
struct Explorer {
  Exploration kind = Exploration::epsilon_greedy;
  double epsilon = 0.1;
  double temperature = 1.0;

  static Explorer at_attempt(const LearnParams& p, int attempt) {
    return {p.exploration, p.epsilon.at(attempt), p.temperature.at(attempt)};
  }
};

// a greedy action, ties broken uniformly at random
// (the stream is drawn exactly when there is more than one greedy action; inlined into the
// step loop like select_action)
[[gnu::always_inline]] inline Action greedy_random_ties(const double* row, Rng& rng) {
  const double best = max_value(row);
  ActionMask ties = 0;
  for (int a = 0; a < kActionCount; ++a) ties |= static_cast<ActionMask>(row[a] == best) << a;
  const std::uint32_t count = mask_size(ties);
  if (count == 0) return Action::up;  // a NaN row (inputs are bounded so that none arises)
  return static_cast<Action>(mask_member(ties, count == 1 ? 0 : rng.below(count)));
}

// p(a) proportional to exp(Q(s,a) / temperature), shifted by the maximum for stability
inline Action boltzmann(const double* row, double temperature, Rng& rng) {
  const double best = max_value(row);
  double weight[kActionCount];
  double total = 0.0;
  for (int a = 0; a < kActionCount; ++a) total += weight[a] = std::exp((row[a] - best) / temperature);
  double u = rng.uniform01() * total;
  for (int a = 0; a < kActionCount - 1; ++a) {
    if (u < weight[a]) return static_cast<Action>(a);
    u -= weight[a];
  }
  return static_cast<Action>(kActionCount - 1);
}

// (inlined at its three call sites in the step loop: a call there costs more than the choice)
[[gnu::always_inline]] inline Action select_action(const double* row, const Explorer& x, Rng& rng) {
  if (x.kind == Exploration::boltzmann) return boltzmann(row, x.temperature, rng);
  if (rng.uniform01() < x.epsilon) return static_cast<Action>(rng.below(kActionCount));
  return greedy_random_ties(row, rng);
}

}  // namespace swarmnav
