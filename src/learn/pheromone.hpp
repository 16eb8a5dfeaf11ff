// the pheromone field of Phe-Q / Phe-SARSA (thesis §5.3; docs/algorithms.md "Pheromone field"): one field per run,
// shared by all agents. Deposits aggregate up to saturation; every step the field evaporates
// and diffuses to the 4 neighbours; walls and fixed obstacles hold none.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "core/cell.hpp"
#include "core/numerical_error.hpp"
#include "learn/aligned_allocator.hpp"
#include "learn/pheromone_step.hpp"

namespace swarmnav {

struct PheromoneParams {
  double max = 100.0;         // saturation Phi_max
  double search = 1.0;        // phi_s, deposited on each cell entered on the way to the goal
  double nest = 10.0;         // phi_n, deposited on each cell of the loop-free path home
  double evaporation = 0.01;  // fraction lost per step
  double diffusion = 0.05;    // fraction a cell shares with its free neighbours per step
};

class PheromoneField {
 public:
  // blocked[i] != 0: a fixed obstacle, which never holds pheromone
  // `highway_target`: the SIMD target its step runs on, Highway's HWY_* bit (highway_bit in
  // lane_trainer.hpp), 0 for the best this CPU runs; the same bytes on every one
  PheromoneField(const Grid& grid, const std::vector<std::uint8_t>& blocked, const PheromoneParams& params,
                 std::int64_t highway_target = 0);

  void clear();
  // aggregation capped at saturation
  void deposit(int cell, double amount) {
    // the field is capped and its step is a weighted mean, so a finite deposit keeps it finite
    require_finite(amount,
                   [&] { return "pheromone deposit on cell " + std::to_string(cell) + " is " + number_text(amount); });
    float& p = level_[padded(cell)];
    const float v = p + static_cast<float>(amount);
    p = v > max_ ? max_ : v;
  }
  // one step of evaporation and diffusion: a cell keeps (1 - e)(1 - d k/4) of its own
  // pheromone and gets (1 - e) d/4 of each of its k free neighbours'; the result is capped
  void step();
  // step() takes whole blocks in AVX-512 registers where the field's target is AVX-512 (or the
  // best, on a CPU that has it) and a padded row fits a block (n <= 15), else this route, by
  // loads, on the field's target; the same bytes on every route (tested)
  void step_portable();
  bool steps_in_registers() const { return in_registers_; }

  // belief B(s, a) = sum of Phi over N_a / (|N_a| Phi_max), N_a = the cell a leads to and its
  // neighbours, counting only cells inside the grid that are not fixed obstacles (thesis 5.1)
  double belief(int cell, Action a) const {
    const int k = cell * kActionCount + static_cast<int>(a);
    const int* hood = &hood_[static_cast<std::size_t>(k) * kHood];
    float sum = 0.0f;
    for (int j = 0; j < kHood; ++j) sum += level_[hood[j]];  // adding an empty cell adds +0
    return static_cast<double>(sum) * hood_scale_[k];
  }

  double level(int cell) const { return static_cast<double>(level_[padded(cell)]); }
  double total() const;
  std::vector<float> levels() const;  // one per cell, row-major from the bottom row
  const Grid& grid() const { return grid_; }

  // for LaneTrainer, which reads and deposits from SIMD lanes as belief() and deposit() do: the
  // levels (another array after every step()), each cell's index into them, and N_a of each
  // (cell, action) as kHood indices (a missing cell's is 0, which holds no pheromone) and its scale
  static constexpr int kHood = 5;
  float* level_data() { return level_.data(); }
  int level_index(int cell) const { return padded(cell); }
  std::span<const int, kHood> hood(int cell, Action a) const {
    return std::span<const int, kHood>(
        &hood_[static_cast<std::size_t>(cell * kActionCount + static_cast<int>(a)) * kHood], kHood);
  }
  double hood_scale(int cell, Action a) const { return hood_scale_[cell * kActionCount + static_cast<int>(a)]; }
  float cap() const { return max_; }

 private:
  void step_in_registers();
  int padded(int cell) const { return origin_ + (cell / grid_.n + 1) * width_ + cell % grid_.n + 1; }

  Grid grid_;
  int width_;   // n + 1: a ring of blocked cells makes the walls, one column of
                // it both a row's right wall and the next row's left (the
                // stencil then runs 7 blocks of 16 on a 10 x 10 grid, not 8)
  int origin_;  // empty cells before the padded grid, so that the
                // stencil's blocks start on cache lines
  int blocks_;  // the stencil's run of cells, in blocks of kBlock
  // single precision: the stencil then runs sixteen cells per AVX-512 instruction, and a
  // level in [0, 100] needs no more than float's 7 digits
  float max_;
  bool in_registers_ = false;        // step() takes step_in_registers()
  stencil::StencilStep by_loads_;    // step_portable()'s, on the field's target
  static constexpr int kBlock = 16;  // one AVX-512 register of floats, two AVX2, four SSE
  // aligned to cache lines: with malloc's 16 bytes a block's loads and stores would straddle
  // lines differently from run to run (the benchmark of one step alone still reads 21 or ~50 ns
  // from one process to the next: bench/RESULTS.md "The learners")
  using Levels = std::vector<float, AlignedAllocator<float, kBlock * sizeof(float)>>;
  Levels level_, next_;  // padded cells, then slack for the last block
  Levels self_;          // per padded cell: (1 - e)(1 - d k / 4), 0 where blocked
  Levels gain_;          // per padded cell: (1 - e) d / 4, 0 where blocked
  // N_a of every (cell, action): kHood padded indices, the missing ones filled with index 0,
  // a cell before the stencil's run that it never writes, so that every belief is the same five loads
  std::vector<int> hood_;
  std::vector<double> hood_scale_;  // 1 / (|N_a| Phi_max), 0 when N_a is empty
};

// xi, the weight of the belief: a sigmoid of the attempt index (or of arrivals so far)
struct XiSchedule {
  double max = 1.0;
  double midpoint = 200.0;
  double width = 50.0;
  double at(double x) const;
};

}  // namespace swarmnav
