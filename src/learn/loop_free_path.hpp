// LoopFreePath: an agent's path from the nest with every loop erased as it is closed, so
// that the return trip of Phe-* walks home along the agent's own path without its detours
#pragma once

#include <cstddef>
#include <stdexcept>
#include <vector>

namespace swarmnav {

// Kept as each cell's last exit: chronological loop erasure of a walk w_0 .. w_T is the path
// that starts at w_0 and goes from each of its cells to the cell the walk entered after its
// last visit there, until w_T (Lawler's last-exit form). A step is then one store, with no
// search and no branch; the path itself is read only on arrival.
// a path kept as last exits, walked: f on each cell from `start` by exit[c] to `end` (a
// loop-free path visits each of the `cells` cells at most once); LaneTrainer's lanes keep
// their paths in this form too
template <class Cell, class F>
void follow_last_exits(const Cell* exit, std::size_t cells, Cell start, Cell end, F&& f) {
  Cell c = start;
  for (std::size_t k = 0; k < cells; ++k) {
    f(c);
    if (c == end) return;
    c = exit[c];
  }
  throw std::logic_error("LoopFreePath: the exits do not lead to the current cell");  // not reachable
}

class LoopFreePath {
 public:
  explicit LoopFreePath(int cells) : exit_(cells, 0) {}

  // a new walk from `start`: exits left by an earlier walk are never read (the path follows
  // only cells this walk has left since, each by the exit it wrote last)
  void restart(int start) { start_ = last_ = start; }

  // entering a cell from the last one; re-entering the last cell, as a refused move does,
  // writes a self-exit that the walk's next move out of it overwrites, and the path never
  // reads the current cell's exit
  void enter(int cell) {
    exit_[last_] = cell;
    last_ = cell;
  }

  // the path's cells in order, from the start to the current cell
  template <class F>
  void for_each(F&& f) const {
    follow_last_exits(exit_.data(), exit_.size(), start_, last_, f);
  }
  std::vector<int> cells() const {
    std::vector<int> out;
    for_each([&](int c) { out.push_back(c); });
    return out;
  }

 private:
  std::vector<int> exit_;  // per cell: the cell the walk entered after its last visit there
  int start_ = 0, last_ = 0;
};

}  // namespace swarmnav
