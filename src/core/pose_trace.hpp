// a robot's pose at the end of one step, as validation records it (poses.csv) and the
// renderers draw it: plain numbers, no engine behind them
#pragma once

#include <vector>

namespace swarmnav {

struct PoseSample {
  int rollout = 0;
  int agent = 0;
  int step = 0;        // env step, from 1 (0: the start pose)
  double time = 0.0;   // simulated seconds
  double x = 0.0, y = 0.0, heading = 0.0;  // metres, radians (0 along +x, counter-clockwise)
};

using PoseTrace = std::vector<PoseSample>;

}  // namespace swarmnav
