// LoopFreePath: an agent's path from the nest with every loop erased as it is closed, so
// that the return trip of Phe-* walks home along the agent's own path without its detours
#pragma once

#include <span>
#include <vector>

#include "core/branch_free.hpp"

namespace swarmnav {

class LoopFreePath {
 public:
  // a loop-free path visits each cell at most once, so `cells` slots always suffice
  explicit LoopFreePath(int cells) : cells_(cells), position_(cells, 0) {}

  void restart(int start) {
    size_ = 0;  // every position is stale now: no clearing
    enter(start);
  }

  // entering a cell already on the path erases the loop back to it (re-entering the last
  // cell, as a refused move does, changes nothing); no branch: on a random walk whether a
  // cell is on the path is a coin toss the CPU would mispredict
  void enter(int cell) {
    // position_ may be stale (left by an erased loop or an earlier attempt): it counts only
    // if the path still holds the cell there
    // (& rather than &&, which would be a branch; cells_[p] is always a slot of the array)
    const int p = position_[cell];
    const int at = pick((p < size_) & (cells_[p] == cell), p, size_);
    cells_[at] = cell;
    position_[cell] = at;
    size_ = at + 1;
  }

  std::span<const int> cells() const { return {cells_.data(), static_cast<std::size_t>(size_)}; }

 private:
  std::vector<int> cells_;     // the path, in its first size_ slots
  std::vector<int> position_;  // where a cell was last put in the path (valid if cells_ agrees)
  int size_ = 0;
};

}  // namespace swarmnav
