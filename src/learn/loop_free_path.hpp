// LoopFreePath: an agent's path from the nest with every loop erased as it is closed, so
// that the return trip of Phe-* walks home along the agent's own path without its detours
#pragma once

#include <span>
#include <vector>

namespace swarmnav {

class LoopFreePath {
 public:
  // a loop-free path visits each cell at most once, so `cells` slots always suffice
  explicit LoopFreePath(int cells) : cells_(cells), position_(cells, -1) {}

  void restart(int start) {
    for (int k = 0; k < size_; ++k) position_[cells_[k]] = -1;
    size_ = 0;
    enter(start);
  }

  // entering a cell already on the path erases the loop back to it
  void enter(int cell) {
    if (position_[cell] >= 0) {
      while (cells_[size_ - 1] != cell) position_[cells_[--size_]] = -1;
      return;
    }
    position_[cell] = size_;
    cells_[size_++] = cell;
  }

  std::span<const int> cells() const { return {cells_.data(), static_cast<std::size_t>(size_)}; }

 private:
  std::vector<int> cells_;     // the path, in its first size_ slots
  std::vector<int> position_;  // index of a cell in the path, -1 when off it
  int size_ = 0;
};

}  // namespace swarmnav
