// replacing eligibility traces of one agent (docs/semantics.md §3): e(s, a) = 1 on a visit,
// e <- gamma lambda e after every update, and the entries whose trace fell below kTraceFloor
// dropped, so that a step credits a bounded list and not the whole table
#pragma once

#include <cstddef>
#include <vector>

#include "core/cell.hpp"

namespace swarmnav {

// a trace below this credits less than a thousandth of a TD error: dropped (with gamma lambda
// = 0.891 after 60 steps)
inline constexpr double kTraceFloor = 1e-3;

class Traces {
 public:
  explicit Traces(int states) : trace_(static_cast<std::size_t>(states) * kActionCount, 0.0) {}

  // entry k visited: its trace set to 1 (replacing, not accumulating)
  void replace(int k) {
    if (trace_[k] == 0.0) active_.push_back(k);
    trace_[k] = 1.0;
  }
  void decay(double factor) {
    credit_and_decay(factor, [](int, double) {});
  }
  // credit(k, e) for every traced entry, then its trace times `factor` (dropped below the
  // floor): one pass, the update's inner loop
  template <class Credit>
  void credit_and_decay(double factor, Credit&& credit) {
    std::size_t kept = 0;
    for (int k : active_) {
      credit(k, trace_[k]);
      const double e = trace_[k] * factor;
      trace_[k] = e < kTraceFloor ? 0.0 : e;
      active_[kept] = k;
      kept += e >= kTraceFloor;
    }
    active_.resize(kept);
  }
  void clear() {
    for (int k : active_) trace_[k] = 0.0;
    active_.clear();
  }
  const std::vector<int>& active() const { return active_; }  // in the order they were first traced
  double at(int k) const { return trace_[k]; }

 private:
  std::vector<double> trace_;  // [state * 4 + action]
  std::vector<int> active_;    // the entries with a trace
};

}  // namespace swarmnav
