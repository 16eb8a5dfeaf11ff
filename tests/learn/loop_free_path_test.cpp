#include "learn/loop_free_path.hpp"

#include <gtest/gtest.h>

using namespace swarmnav;

TEST(LoopFreePath, LoopsAreErasedAsTheyClose) {
  LoopFreePath p(20);
  p.restart(0);
  for (int c : {1, 2, 3, 2, 5, 6, 1, 7}) p.enter(c);
  // 0 1 2 3 2 -> 0 1 2; then 5 6; back to 1 -> 0 1; then 7
  EXPECT_EQ(p.cells(), (std::vector<int>{0, 1, 7}));
  p.restart(4);
  EXPECT_EQ(p.cells(), (std::vector<int>{4}));
  p.enter(2);
  EXPECT_EQ(p.cells(), (std::vector<int>{4, 2}));  // 2 was cleared by the restart
}
