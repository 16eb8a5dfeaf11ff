// LoopFreePath: an agent's path from the nest with every loop erased as it is closed, so
// that the return trip of Phe-* walks home along the agent's own path without its detours
#pragma once

#include <vector>

namespace swarmnav {

class LoopFreePath {
 public:
  explicit LoopFreePath(int cells) : position_(cells, -1) {}

  void restart(int start) {
    for (int c : cells_) position_[c] = -1;
    cells_.clear();
    enter(start);
  }

  // entering a cell already on the path erases the loop back to it
  void enter(int cell) {
    if (position_[cell] >= 0) {
      while (cells_.back() != cell) {
        position_[cells_.back()] = -1;
        cells_.pop_back();
      }
      return;
    }
    position_[cell] = static_cast<int>(cells_.size());
    cells_.push_back(cell);
  }

  const std::vector<int>& cells() const { return cells_; }

 private:
  std::vector<int> cells_;
  std::vector<int> position_;  // index of a cell in cells_, -1 when off the path
};

}  // namespace swarmnav
