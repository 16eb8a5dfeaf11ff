// RunLog: what one run (a "simulation" of the thesis) leaves behind
#pragma once

#include <cstdint>
#include <vector>

namespace swarmnav {

// the pheromone field after one attempt, one level per cell (row-major from the bottom row)
struct FieldSnapshot {
  int attempt = 0;  // 1-based
  std::vector<float> level;
};

// the loop a greedy walk that never arrives ends in
struct GreedyLoop {
  int length = 0;        // its cells (1: a move into a wall or an obstacle, again and again)
  bool in_band = false;  // every one of them a goal cell
};

struct RunLog {
  int agents = 1;
  std::vector<int> makespan;       // per attempt: step of the last arrival, the cap if one never arrived
  std::vector<int> agent_length;   // [attempt * agents + i]: steps of agent i, the cap if it never arrived
  std::int64_t agent_steps = 0;    // moves made by all agents over all attempts
  // after every evaluate_every-th attempt: the greedy evaluation then, its mean makespan over
  // the goal cells (the cap where a walk does not arrive)
  std::vector<double> evaluation;
  int rollouts = 1;                // greedy walks per goal cell (several with obstacles moving)
  std::vector<int> greedy;         // greedy makespan after training, [goal cell * rollouts + rollout]
  std::vector<std::uint8_t> greedy_arrived;  // and whether every agent arrived there
  std::vector<std::vector<int>> greedy_paths;  // each agent's cells on the walk to the first goal cell
  // one agent whose walk's state is its cell: per goal cell, the loop a walk that never arrives
  // ends in (length 0 where it arrives)
  std::vector<GreedyLoop> greedy_loops;
  double q_abs_max = 0.0;          // largest |Q| over the agents' tables after training
  double cohesion_sum = 0.0;       // sum over steps of the mean pairwise Manhattan distance
  std::int64_t cohesion_steps = 0; //   between agents still searching (steps with two or more)
  std::vector<FieldSnapshot> pheromone;  // on request: the field every few attempts
  double seconds = 0.0;            // compute time of this run (timing.json only)
};

}  // namespace swarmnav
