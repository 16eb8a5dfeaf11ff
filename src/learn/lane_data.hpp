// the lane trainer's model (constant, shared by the lanes) and data (per lane, changing), and
// its step kernel, compiled once per SIMD target: internal to lane_trainer.cpp and lane_step.cpp
#pragma once

#include <cmath>
#include <cstdint>
#include <vector>

#include "learn/lanes.hpp"
#include "learn/pheromone.hpp"

namespace swarmnav::lanes {

inline constexpr int kMaxAgents = 8;
inline constexpr int kMaxMovers = 8;
inline constexpr int kHoodBits = 12;  // a field of at most 4096 levels (a world up to 62 x 62)

// what every lane shares: the GridModel's tables as 64-bit words (for loads by lane) or bit
// boards, the rewards and the learner's constants
struct LaneModel {
  int agents = 1;
  int movers = 0;
  int cells = 0;  // also the sentinel a blocked obstacle move points at
  int max_steps = 0;
  bool sarsa = false;
  double alpha = 0.1, gamma = 0.99;
  double step_reward = -1.0, collision_reward = -100.0, goal_reward = 100.0;
  std::vector<std::int64_t> next;        // GridModel::next
  std::vector<std::int64_t> mover_next;  // GridModel::mover_next
  // on a grid of at most 128 cells, the same two tables as bits in a register: bit cell * 4 + a
  // set where the move leads to cell + delta[a] (else a wall, a fixed obstacle, off the region)
  bool bit_boards = false;
  alignas(64) std::int64_t delta[8] = {};  // up, down, left, right: +n, -n, -1, +1
  // by 4-bit mask of open moves: delta[a] + n of its k-th member a in bits 16 k (one lookup
  // gives an obstacle's four possible steps before its draw picks one)
  alignas(64) std::int64_t steps_by_open[16] = {};
  alignas(64) std::int64_t agent_board[8] = {};
  alignas(64) std::int64_t mover_board[kMaxMovers][8] = {};
  std::int64_t n = 10;  // the grid's side
  // Phe-*: what PheromoneField says of its levels (PheromoneField::LaneView), as the kernel reads it
  bool pheromone = false;
  std::vector<std::int64_t> level_of_cell;    // each cell's index into the levels
  std::vector<std::int64_t> hood_packed;      // per (cell, action): N_a's kHood level indices, 12 bits
                                              // each, and |N_a| in the bits above
  alignas(64) double scale_of_count[8] = {};  // 1 / (|N_a| Phi_max) by |N_a|
  // *-Swarm scored by its attempt: E <- d E + r every step
  bool score_attempts = false;
  double score_discount = 1.0;
  double search = 0.0, nest = 0.0;  // Phe-*: phi_s, phi_n
  float cap = 0.0f;                 // Phe-*: Phi_max
};

// every lane's env and learners, lane l of each array belonging to the run in lane l
struct LaneData {
  // per agent: its cell, the state and action of its pending update, whether it searches (-1
  // or 0), its steps this attempt (the cap until it arrives), its table's offset
  Lanes<std::int64_t> cell[kMaxAgents], state[kMaxAgents], action[kMaxAgents], searching[kMaxAgents];
  Lanes<std::int64_t> length[kMaxAgents], table[kMaxAgents];
  RngLanes agent_rng[kMaxAgents];
  Lanes<std::int64_t> mover[kMaxMovers];
  RngLanes mover_rng[kMaxMovers];
  Lanes<std::int64_t> goal, steps, live, agent_steps, cohesion_steps;  // live: -1 or 0
  Lanes<double> epsilon, cohesion_sum;
  // uniform01 of a draw x is below epsilon exactly when x >> 11 is below this (explore_below)
  Lanes<std::int64_t> explore_below;
  // Phe-*: each agent's LoopFreePath (its start, and its exits' offset into path_exit),
  // every lane's field and the address of its levels, xi, arrivals so far
  std::int64_t start[kMaxAgents] = {};
  Lanes<std::int64_t> path_base[kMaxAgents];
  std::int64_t* path_exit = nullptr;
  PheromoneField* field[kLanes] = {};
  Lanes<std::int64_t> levels, arrivals;
  Lanes<double> xi;
  Lanes<double> score[kMaxAgents];  // *-Swarm: each agent's score of the attempt
  // a Q value that went non-finite: where (the kernel returns at once, before storing it); of
  // several in one step, the lowest agent's, then the lowest lane's, whatever the target
  int bad_lane = -1, bad_agent = 0;
  std::int64_t bad_state = 0, bad_action = 0;
  double bad_value = 0.0;
};

// the threshold of Rng::uniform01() < epsilon on the draw's top 53 bits X: X 2^-53 < epsilon
// exactly when X < ceil(epsilon 2^53) (X an integer, the scaling by 2^53 exact); 0 where no X
// is below (epsilon zero, negative or NaN), 2^53 where every X is
inline std::int64_t explore_below(double epsilon) {
  if (!(epsilon > 0.0)) return 0;
  return epsilon >= 1.0 ? std::int64_t{1} << 53 : static_cast<std::int64_t>(std::ceil(epsilon * 0x1.0p53));
}

// steps every live lane until one or more lanes end an attempt (or a Q value goes
// non-finite); returns the mask of the lanes that ended. `q`: every lane's tables. Every
// target's kernel steps the lanes alike, so the lanes end their attempts at the same calls.
using StepKernel = unsigned (*)(const LaneModel& m, LaneData& d, double* q);
// the kernel compiled for a Highway target (one of its HWY_* bits), or, for 0 or a target this
// CPU cannot run, the best this CPU runs among those compiled (the portable one at worst)
StepKernel step_kernel(std::int64_t target);
// the Highway targets compiled that this CPU runs (HWY_* bits)
std::int64_t kernel_targets();

// the rare draws Lemire's method rejects, redone lane by lane with Rng from the state the
// kernel left (which it did not advance on those lanes)
// (choice: the epsilon-greedy choice from row index `row` into q; mover: among the candidate
// cells whose bits `open` holds)
void redo_choice(LaneData& d, int agent, unsigned lanes, const double* q, const Lanes<std::int64_t>& row,
                 Lanes<std::int64_t>& action);
void redo_mover(LaneData& d, int mover, unsigned lanes, const Lanes<std::int64_t> (&candidates)[4],
                const Lanes<std::int64_t>& open);

// Phe-*: on arrival phi_n along agent's loop-free path home (from its start by the exits to
// `cell`, where it arrived), lane by lane with PheromoneField::deposit; and every live lane's
// field steps (its levels move: `levels` follows)
void lay_home(LaneData& d, int agent, unsigned lanes, const Lanes<std::int64_t>& cell, double nest);
void step_fields(LaneData& d, unsigned lanes);

}  // namespace swarmnav::lanes
