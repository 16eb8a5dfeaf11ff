#include "learn/loop_free_path.hpp"

#include <gtest/gtest.h>

#include <vector>

using namespace swarmnav;

namespace {
std::vector<int> path_of(const LoopFreePath& p) { return {p.cells().begin(), p.cells().end()}; }
}  // namespace

TEST(LoopFreePath, LoopsAreErasedAsTheyClose) {
  LoopFreePath p(20);
  p.restart(0);
  for (int c : {1, 2, 3, 2, 5, 6, 1, 7}) p.enter(c);
  // 0 1 2 3 2 -> 0 1 2; then 5 6; back to 1 -> 0 1; then 7
  EXPECT_EQ(path_of(p), (std::vector<int>{0, 1, 7}));
  p.restart(4);
  EXPECT_EQ(path_of(p), (std::vector<int>{4}));
  p.enter(2);
  EXPECT_EQ(path_of(p), (std::vector<int>{4, 2}));  // 2 was cleared by the restart
}
