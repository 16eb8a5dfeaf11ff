// the lane trainer's step, a chunk of runs per instruction: GridEnv::step and Trainer's update
// written once more over lanes, without a branch on any lane's data (a lane's condition is a
// mask), compiled by Highway for every SIMD target and chosen at run time (step_kernel). Each
// phase carries the name of the scalar code it mirrors; tests hold the two to the same bytes on
// every target.
#include "learn/hwy_targets.hpp"  // first: the targets compiled

#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "learn/lane_step.cpp"
#include <hwy/foreach_target.h>  // IWYU pragma: keep
#include <hwy/highway.h>

#include <limits>

#include "core/action_mask.hpp"
#include "core/grid_model.hpp"
#include "learn/lane_data.hpp"
#include "learn/lane_ops-inl.hpp"

HWY_BEFORE_NAMESPACE();
namespace swarmnav::lanes::HWY_NAMESPACE {
namespace {

// mask_size of a 4-bit mask: its nibble of a table of the bit counts of 0..15
HWY_INLINE I64 size_of(I64 mask) {
  return hn::And(hn::BitCast(di, shift_right(hn::Set(du, std::uint64_t{0x4332322132212110}), hn::ShiftLeft<2>(mask))),
                 splat(std::int64_t{15}));
}

// r[a] of each lane: one of four values (a row's, or the candidate cells of the four moves),
// chosen without a load
template <class V>
HWY_INLINE V value_of_action(const V (&r)[4], I64 a) {
  return select(eq(a, splat(std::int64_t{0})), r[0],
                select(eq(a, splat(std::int64_t{1})), r[1], select(eq(a, splat(std::int64_t{2})), r[2], r[3])));
}

// max_value of each lane's row
HWY_INLINE F64 max_value(const F64 (&r)[4]) {
  F64 best = r[0];
  best = select(gt(r[1], best), r[1], best);
  best = select(gt(r[2], best), r[2], best);
  return select(gt(r[3], best), r[3], best);
}

// Trainer's select_action (epsilon-greedy, random ties) on the lanes of `on`, from the row
// r = q[row + a] (loaded by the caller, who uses it again): returns the action, which is `action`
// on the other lanes; the stream advances on those lanes only. (Returned, not stored and loaded
// again: a load of a masked store's bytes waits for the store to retire.)
HWY_INLINE I64 select_action(LaneData& d, int agent, std::size_t c, const F64 (&r)[4], const double* q, I64 row, M on,
                             I64 action) {
  RngLanes& rng = d.agent_rng[agent];
  U64 s[4] = {load(rng.s[0], c), load(rng.s[1], c), load(rng.s[2], c), load(rng.s[3], c)};
  const U64 first = next(s);  // the epsilon draw
  const U64 once[4] = {s[0], s[1], s[2], s[3]};
  const U64 second = next(s);  // the action or tie draw, kept only where one was needed
  const M explore = lt(hn::BitCast(di, hn::ShiftRight<11>(first)), load(d.explore_below, c));  // uniform01 < epsilon
  const F64 best = max_value(r);
  const M t0 = eq(r[0], best), t1 = eq(r[1], best), t2 = eq(r[2], best), t3 = eq(r[3], best);
  const I64 ties =
      hn::Or(hn::Or(hn::IfThenElseZero(t0, splat(std::int64_t{1})), hn::IfThenElseZero(t1, splat(std::int64_t{2}))),
             hn::Or(hn::IfThenElseZero(t2, splat(std::int64_t{4})), hn::IfThenElseZero(t3, splat(std::int64_t{8}))));
  const I64 count = to_int(t0) + to_int(t1) + to_int(t2) + to_int(t3);
  // exploring: below(4); greedy: the only tie, or below(count) among several
  const M drawn = either(explore, gt(count, splat(std::int64_t{1})));
  const Below k = below(second, select(explore, splat(std::int64_t{4}), count));
  const I64 greedy = member(ties, select(drawn, k.value, none()));
  const M commit = and_not(both(drawn, k.reject), on);
  const I64 chosen = select(commit, select(explore, k.value, greedy), action);
  for (int w = 0; w < 4; ++w) store(select(commit, select(drawn, s[w], once[w]), load(rng.s[w], c)), rng.s[w], c);
  if (const unsigned redo = bits(both(both(on, drawn), k.reject), c)) [[unlikely]] {
    Lanes<std::int64_t> rows, actions;
    store(row, rows, c);
    store(chosen, actions, c);
    redo_choice(d, agent, redo, q, rows, actions);
    return load(actions, c);
  }
  return chosen;
}

// the four bits of `cell` in a board of bit cell * 4 + a (a cell's four never straddle a word)
HWY_INLINE I64 board_bits(const std::int64_t (&board)[8], I64 cell) {
  const U64 word = hn::BitCast(du, lookup8(board, hn::ShiftRight<4>(cell)));
  const I64 by = hn::ShiftLeft<2>(hn::And(cell, splat(std::int64_t{15})));
  return hn::And(hn::BitCast(di, shift_right(word, by)), splat(std::int64_t{15}));
}
HWY_INLINE I64 delta_of(const LaneModel& m, I64 a) { return lookup8(m.delta, a); }
// field k of a word of LaneModel::steps_by_open
HWY_INLINE I64 step_of(I64 steps, I64 k) {
  return hn::And(hn::BitCast(di, shift_right(hn::BitCast(du, steps), hn::ShiftLeft<4>(k))),
                 splat(std::int64_t{0xffff}));
}

// GridModel::next[cell * 4 + a] (kNoCell for a wall or a fixed obstacle)
HWY_INLINE I64 next_cell(const LaneModel& m, I64 cell, I64 a) {
  if (!m.bit_boards) return gather(m.next.data(), hn::ShiftLeft<2>(cell) + a);
  const I64 open = hn::And(hn::BitCast(di, shift_right(hn::BitCast(du, board_bits(m.agent_board, cell)), a)),
                           splat(std::int64_t{1}));
  return select(ne(open, none()), cell + delta_of(m, a), splat(std::int64_t{kNoCell}));
}

// arrays of one value per agent: as many as kAgents (so that, the phases inlined and every
// index a constant, the compiler keeps them in registers), or room for any count
template <int kAgents>
inline constexpr int kRoom = kAgents > 0 ? kAgents : kMaxAgents;

// a value no cell and no candidate takes
inline constexpr std::int64_t kNotACell = std::numeric_limits<std::int64_t>::min();

// GridEnv::move_obstacles: obstacle by obstacle, to a random free 4-neighbour of its region
// (no agent still searching, no goal, no obstacle: the occupancy word's 0), or it stays.
// Each obstacle waits on where the one before it went: that comparison comes last, and the
// chain from it to the next position is kept short (the count of open moves from a table, the
// step looked up by the open moves while the draw is made, not a cascade of selects).
// kMovers, kAgents > 0: that many, on bit boards, every loop unrolled at compile time (a loop
// of two or three turns nested in the candidates' costs more in branches than its work); 0:
// the model's counts, on bit boards or tables
template <int kMovers, int kAgents>
HWY_INLINE void move_obstacles_of(const LaneModel& m, LaneData& d, std::size_t c) {
  const int movers = kMovers > 0 ? kMovers : m.movers, agents = kAgents > 0 ? kAgents : m.agents;
  const bool boards = kMovers > 0 || m.bit_boards;
  const I64 sentinel = splat(static_cast<std::int64_t>(m.cells)), goal = load(d.goal, c);
  const M live = mask_of(load(d.live, c));
  // the cells of the agents still searching, the others' a value no candidate takes: a
  // blocking test per agent is then one comparison
  I64 searcher[kRoom<kAgents>], mover[kMovers > 0 ? kMovers : kMaxMovers];
  for (int i = 0; i < agents; ++i)
    searcher[i] = select(mask_of(load(d.searching[i], c)), load(d.cell[i], c), splat(kNotACell));
  for (int o = 0; o < movers; ++o) mover[o] = load(d.mover[o], c);
#pragma GCC unroll 8
  for (int j = 0; j < movers; ++j) {
    const I64 from = mover[j], from_less_n = from - splat(m.n);
    const I64 moves = hn::ShiftLeft<2>(from + splat(static_cast<std::int64_t>(j) * m.cells));
    I64 candidate[4], open = none();
    const I64 region = boards ? board_bits(m.mover_board[j], from) : none();
#pragma GCC unroll 4
    for (int a = 0; a < 4; ++a) {
      const I64 bit = splat(std::int64_t{1} << a);
      // (on bit boards a move off the region is its bit missing from `region`: its candidate
      // cell, whatever it is, never opens)
      candidate[a] = boards ? from + splat(m.delta[a]) : gather(m.mover_next.data(), moves + splat(std::int64_t{a}));
      // free while it differs from everything that blocks it: each test a compare under the
      // mask of the ones before (on AVX-512 one instruction, no mask logic to queue on its one
      // port)
      M free = boards ? ne(candidate[a], goal) : ne_within(ne(candidate[a], goal), candidate[a], sentinel);
      for (int i = 0; i < agents; ++i) free = ne_within(free, candidate[a], searcher[i]);
      for (int o = 0; o < movers; ++o)
        if (o != j && o != j - 1) free = ne_within(free, candidate[a], mover[o]);
      if (j > 0) free = ne_within(free, candidate[a], mover[j - 1]);
      open = hn::Or(open, hn::IfThenElseZero(free, boards ? hn::And(region, bit) : bit));
    }
    const I64 count = size_of(open);
    const M on = both(live, gt(count, none()));
    RngLanes& rng = d.mover_rng[j];
    U64 s[4] = {load(rng.s[0], c), load(rng.s[1], c), load(rng.s[2], c), load(rng.s[3], c)};
    const Below k = below(next(s), count);
    const I64 to = boards ? from_less_n + step_of(lookup16(m.steps_by_open, open), k.value)
                          : value_of_action(candidate, member(open, k.value));
    const M commit = and_not(k.reject, on);
    mover[j] = select(commit, to, from);
    for (int w = 0; w < 4; ++w) store(select(commit, s[w], load(rng.s[w], c)), rng.s[w], c);
    if (const unsigned redo = bits(both(on, k.reject), c)) [[unlikely]] {
      store(mover[j], d.mover[j], c);
      Lanes<std::int64_t> candidates[4], opens;
      for (int b = 0; b < 4; ++b) store(candidate[b], candidates[b], c);
      store(open, opens, c);
      redo_mover(d, j, redo, candidates, opens);
      mover[j] = load(d.mover[j], c);
    }
  }
  for (int o = 0; o < movers; ++o) store(mover[o], d.mover[o], c);
}
HWY_INLINE void move_obstacles(const LaneModel& m, LaneData& d, std::size_t c) {
  // the thesis's worlds: two or three obstacles moving, one, two or four agents
  switch (m.bit_boards ? m.movers * 16 + m.agents : 0) {
    case 2 * 16 + 1: return move_obstacles_of<2, 1>(m, d, c);
    case 2 * 16 + 2: return move_obstacles_of<2, 2>(m, d, c);
    case 2 * 16 + 4: return move_obstacles_of<2, 4>(m, d, c);
    case 3 * 16 + 1: return move_obstacles_of<3, 1>(m, d, c);
    case 3 * 16 + 2: return move_obstacles_of<3, 2>(m, d, c);
    case 3 * 16 + 4: return move_obstacles_of<3, 4>(m, d, c);
    default: return move_obstacles_of<0, 0>(m, d, c);
  }
}

// a cell's column and row in doubles (exact: small integers): y = floor((cell + 1/2) / n),
// exact (the quotient is at least 1/(2n) from an integer, far beyond rounding), x = cell - y n
struct Xy {
  F64 x, y;
};
HWY_INLINE Xy cell_xy(const LaneModel& m, I64 cell) {
  const F64 at = to_double(cell);
  const F64 y = hn::Floor((at + splat(0.5)) * splat(1.0 / static_cast<double>(m.n)));
  return {at - y * splat(static_cast<double>(m.n)), y};
}

// CohesionMeter::add: the mean pairwise Manhattan distance of the searching agents, on the
// lanes where two or more search (kAgents > 0: that many agents, the loops unrolled at
// compile time; 0: the model's count). The distances are summed in doubles, exactly (integers
// far below 2^53), as CohesionMeter sums them in integers: no conversion back and forth
template <int kAgents>
HWY_INLINE void measure_cohesion_of(const LaneModel& m, LaneData& d, std::size_t c) {
  const int n = kAgents > 0 ? kAgents : m.agents;
  // (the searching flags as vectors of -1 or 0, the pairs' tests bitwise ands: off the mask
  // registers)
  F64 x[kRoom<kAgents>], y[kRoom<kAgents>], distance = hn::Zero(df);
  I64 on[kRoom<kAgents>], searching = none();
  for (int i = 0; i < n; ++i) {
    const Xy at = cell_xy(m, load(d.cell[i], c));
    x[i] = at.x;
    y[i] = at.y;
    on[i] = load(d.searching[i], c);
    searching = searching - on[i];
  }
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j)
      distance =
          distance + hn::And(hn::BitCast(df, hn::And(on[i], on[j])), hn::Abs(x[i] - x[j]) + hn::Abs(y[i] - y[j]));
  const M counted = both(mask_of(load(d.live, c)), ge(searching, splat(std::int64_t{2})));
  // searching (searching - 1) / 2 pairs, exact in doubles
  const F64 pairs = to_double(searching) * (to_double(searching) - splat(1.0)) * splat(0.5);
  const F64 sum = load(d.cohesion_sum, c);
  store(select(counted, sum + distance / pairs, sum), d.cohesion_sum, c);
  store(load(d.cohesion_steps, c) + to_int(counted), d.cohesion_steps, c);
}
HWY_INLINE void measure_cohesion(const LaneModel& m, LaneData& d, std::size_t c) {
  switch (m.agents) {
    case 2: return measure_cohesion_of<2>(m, d, c);
    case 4: return measure_cohesion_of<4>(m, d, c);
    default: return measure_cohesion_of<0>(m, d, c);
  }
}

// PheromoneField::belief(cell, action): the float sum of the levels of N_a, times its scale
HWY_INLINE F64 belief(const LaneModel& m, I64 levels, I64 cell, I64 action) {
  const I64 hood = gather(m.hood_packed.data(), hn::ShiftLeft<2>(cell) + action);  // one load for five indices
  F32 sum = hn::Zero(df32);
  for (int j = 0; j < PheromoneField::kHood; ++j) {
    const I64 index = hn::And(hn::ShiftRightSame(hood, kHoodBits * j), splat(std::int64_t{(1 << kHoodBits) - 1}));
    sum = sum + gather_levels(levels + hn::ShiftLeft<2>(index));
  }
  // the scale by |N_a|, the packed word's top bits, from a register
  const F64 scale = lookup8(m.scale_of_count, hn::ShiftRightSame(hood, kHoodBits * PheromoneField::kHood));
  return hn::PromoteTo(df, sum) * scale;
}

// Trainer::bootstrap: the value of s' = `cell` from its row r: Q(s', a') [+ xi B(s', a')] for
// SARSA's next action, max over a' of the same for Q-learning
HWY_INLINE F64 bootstrap(const LaneModel& m, const LaneData& d, std::size_t c, const F64 (&r)[4], I64 cell, I64 next) {
  if (!m.pheromone) return m.sarsa ? value_of_action(r, next) : max_value(r);
  const I64 levels = load(d.levels, c);
  const F64 xi = load(d.xi, c);
  if (m.sarsa) return value_of_action(r, next) + xi * belief(m, levels, cell, next);
  F64 v[4];
  for (int a = 0; a < 4; ++a) v[a] = r[a] + xi * belief(m, levels, cell, splat(static_cast<std::int64_t>(a)));
  return max_value(v);
}

// Trainer::lay_trail: phi_s on the cell entered (+0 on a refused move), the cell onto the
// agent's loop-free path (LoopFreePath::enter: the exit from the cell it left), on arrival
// phi_n along the path home
HWY_INLINE void lay_trail(const LaneModel& m, LaneData& d, std::size_t c, int i, M on, I64 left, I64 cell, M entered,
                          M arrived) {
  // PheromoneField::deposit: aggregation capped at saturation
  const I64 at = load(d.levels, c) + hn::ShiftLeft<2>(gather(m.level_of_cell.data(), cell));
  const F32 deposit = hn::DemoteTo(df32, select(entered, splat(m.search), hn::Zero(df)));
  const F32 level = gather_levels(at) + deposit, cap = hn::Set(df32, m.cap);
  scatter_levels(on, at, hn::IfThenElse(level > cap, cap, level));
  scatter(d.path_exit, on, load(d.path_base[i], c) + left, cell);
  if (const unsigned home = bits(both(on, arrived), c)) {
    Lanes<std::int64_t> cells;
    store(cell, cells, c);
    lay_home(d, i, home, cells, m.nest);
  }
}

// one step's values of chunk c's agents, passed from phase to phase
template <int kAgents>
struct AgentsStep {
  static constexpr int n = kRoom<kAgents>;
  I64 state[n], table[n], action[n], cell[n], next[n];
  // searching before the step, arrived in it: -1 or 0 in vector registers (kept across the
  // phases, as masks they would outnumber the mask registers)
  I64 was[n], arrived[n];
  F64 old[n], reward[n], updated[n];
};

// Trainer::select_action before the step: Q(s, a) of each agent's pending update, loaded now,
// off the step's chain of loads (only its own update writes an agent's table): Q-learning
// chooses a from the row of s, SARSA chose it with its last update
template <int kAgents>
HWY_INLINE void select_actions(const LaneModel& m, LaneData& d, const double* q, std::size_t c, M live,
                               AgentsStep<kAgents>& a) {
  const int n = kAgents > 0 ? kAgents : m.agents;
  for (int i = 0; i < n; ++i) {
    a.state[i] = load(d.state[i], c);
    a.table[i] = load(d.table[i], c);
    const I64 row = a.table[i] + hn::ShiftLeft<2>(a.state[i]);
    if (m.sarsa) {
      a.action[i] = load(d.action[i], c);
      a.old[i] = gather(q, row + a.action[i]);
      continue;
    }
    F64 r[4];
    load_rows(q, row, r);
    a.action[i] = select_action(d, i, c, r, q, row, both(live, mask_of(load(d.searching[i], c))), load(d.action[i], c));
    store(a.action[i], d.action[i], c);
    a.old[i] = value_of_action(r, a.action[i]);
  }
}

// GridEnv::move_agents_shared: every searching agent moves against the obstacles as the step
// found them; a refused move stays and costs a collision; the goal ends its search (kMovers > 0:
// that many obstacles moving, their tests unrolled; 0: the model's count)
template <int kAgents, int kMovers>
HWY_INLINE void move_agents_shared_of(const LaneModel& m, LaneData& d, std::size_t c, M live, I64 steps,
                                      AgentsStep<kAgents>& a) {
  const int n = kAgents > 0 ? kAgents : m.agents, movers = kMovers > 0 ? kMovers : m.movers;
  const I64 goal = load(d.goal, c);
  I64 arrivals = load(d.arrivals, c);
  I64 mover[kMovers > 0 ? kMovers : kMaxMovers];
  for (int j = 0; j < movers; ++j) mover[j] = load(d.mover[j], c);
  for (int i = 0; i < n; ++i) {
    const M searching = mask_of(load(d.searching[i], c));
    const M on = both(live, searching);
    const I64 from = load(d.cell[i], c);
    const I64 to = next_cell(m, from, a.action[i]);
    M refused = lt(to, none());
    for (int j = 0; j < movers; ++j) refused = either(refused, eq(to, mover[j]));
    a.cell[i] = select(refused, from, to);
    const M arrived = both(on, eq(to, goal));
    a.arrived[i] = vector_of(arrived);
    a.reward[i] =
        select(arrived, splat(m.goal_reward), select(refused, splat(m.collision_reward), splat(m.step_reward)));
    a.was[i] = vector_of(on);
    store(select(on, a.cell[i], from), d.cell[i], c);
    store(vector_of(and_not(arrived, searching)), d.searching[i], c);
    store(select(arrived, steps, load(d.length[i], c)), d.length[i], c);
    arrivals = arrivals + to_int(arrived);
  }
  store(arrivals, d.arrivals, c);
}
template <int kAgents>
HWY_INLINE void move_agents_shared(const LaneModel& m, LaneData& d, std::size_t c, M live, I64 steps,
                                   AgentsStep<kAgents>& a) {
  // the thesis's worlds: two or three obstacles moving, or none
  switch (m.movers) {
    case 2: return move_agents_shared_of<kAgents, 2>(m, d, c, live, steps, a);
    case 3: return move_agents_shared_of<kAgents, 3>(m, d, c, live, steps, a);
    default: return move_agents_shared_of<kAgents, 0>(m, d, c, live, steps, a);
  }
}

// Trainer's update of every agent that searched: Q(s, a) += alpha (r + gamma boot - Q(s, a)),
// boot 0 at the goal, else the bootstrap value of s' (SARSA choosing its next action first);
// false, with the failure recorded in `d` (unless one of a lower agent was recorded this step),
// when a value is not finite: nothing is stored then. (In phases over all agents, each phase's
// loads independent of one another, so that the CPU overlaps them: agent by agent, each
// update's chain of loads would wait on the last.)
template <int kAgents>
HWY_INLINE bool update_tables(const LaneModel& m, LaneData& d, std::size_t c, double* q, AgentsStep<kAgents>& a) {
  const int n = kAgents > 0 ? kAgents : m.agents;
  F64 r[kRoom<kAgents>][4];
  for (int i = 0; i < n; ++i) load_rows(q, a.table[i] + hn::ShiftLeft<2>(a.cell[i]), r[i]);
  for (int i = 0; i < n; ++i) {
    a.next[i] = none();  // an agent that arrived takes Action::up, as in Trainer
    if (m.sarsa)
      a.next[i] = select_action(d, i, c, r[i], q, a.table[i] + hn::ShiftLeft<2>(a.cell[i]),
                                mask_of(hn::AndNot(a.arrived[i], a.was[i])), none());
  }
  for (int i = 0; i < n; ++i) {
    const F64 boot = select(mask_of(a.arrived[i]), hn::Zero(df), bootstrap(m, d, c, r[i], a.cell[i], a.next[i]));
    a.updated[i] = a.old[i] + splat(m.alpha) * (a.reward[i] + splat(m.gamma) * boot - a.old[i]);
  }
  for (int i = 0; i < n; ++i)
    if (const unsigned bad = bits(and_not(finite(a.updated[i]), mask_of(a.was[i])), c)) [[unlikely]] {
      const int l = __builtin_ctz(bad);
      if (d.bad_lane < 0 || i < d.bad_agent) {
        alignas(64) double values[kLanes];
        hn::Store(a.updated[i], df, values);
        d.bad_lane = l;
        d.bad_agent = i;
        d.bad_state = d.state[i][l];
        d.bad_action = d.action[i][l];
        d.bad_value = values[static_cast<std::size_t>(l) - c];
      }
      return false;
    }
  // the updates stored, the agents' states and actions move on
  I64 agent_steps = load(d.agent_steps, c);
  for (int i = 0; i < n; ++i) {
    const M on = mask_of(a.was[i]);
    scatter(q, on, a.table[i] + hn::ShiftLeft<2>(a.state[i]) + a.action[i], a.updated[i]);
    if (m.sarsa) store(select(on, a.next[i], a.action[i]), d.action[i], c);
    if (m.score_attempts) {
      const F64 score = load(d.score[i], c);
      store(select(on, score * splat(m.score_discount) + a.reward[i], score), d.score[i], c);
    }
    store(select(on, a.cell[i], a.state[i]), d.state[i], c);
    agent_steps = agent_steps + to_int(on);
  }
  store(agent_steps, d.agent_steps, c);
  return true;
}

// Trainer's lay_trail of every agent that searched (it learnt against the field as the step
// found it), then the field evaporates and diffuses (PheromoneField::step)
template <int kAgents>
HWY_INLINE void lay_trails(const LaneModel& m, LaneData& d, std::size_t c, M live, const AgentsStep<kAgents>& a) {
  const int n = kAgents > 0 ? kAgents : m.agents;
  for (int i = 0; i < n; ++i)
    lay_trail(m, d, c, i, mask_of(a.was[i]), a.state[i], a.cell[i], ne(a.cell[i], a.state[i]), mask_of(a.arrived[i]));
  step_fields(d, bits(live, c));
}

// one step of the lanes of chunk c, as GridEnv::step and Trainer::run_attempt make it: returns
// the chunk's lanes that ended an attempt (0 when a Q value went non-finite: update_tables).
// kAgents > 0: that many agents, every loop over them unrolled at compile time, so that a step's
// values stay in registers; 0: the model's count
template <int kAgents>
HWY_INLINE unsigned step_chunk(const LaneModel& m, LaneData& d, double* q, std::size_t c) {
  const M live = mask_of(load(d.live, c));
  AgentsStep<kAgents> a;
  select_actions<kAgents>(m, d, q, c, live, a);  // ⇒ a.state, a.table, a.action, a.old
  const I64 steps = select(live, load(d.steps, c) + splat(std::int64_t{1}), load(d.steps, c));
  store(steps, d.steps, c);
  move_agents_shared<kAgents>(m, d, c, live, steps, a);    // ⇒ a.cell, a.was, a.arrived, a.reward
  if (m.movers > 0) move_obstacles(m, d, c);               // d.mover
  if (m.agents > 1) measure_cohesion(m, d, c);             // d.cohesion_*
  if (!update_tables<kAgents>(m, d, c, q, a)) return 0;    // q, d.state, d.action, d.score
  if (m.pheromone) lay_trails<kAgents>(m, d, c, live, a);  // the fields
  // an attempt ends when every agent has arrived or at the cap
  I64 searching = none();
  for (int i = 0; i < (kAgents > 0 ? kAgents : m.agents); ++i) searching = hn::Or(searching, load(d.searching[i], c));
  return bits(both(live, either(eq(searching, none()), ge(steps, splat(static_cast<std::int64_t>(m.max_steps))))), c);
}

// every chunk one step at a time, in lockstep, until a lane ends an attempt: the lanes end
// their attempts at the same calls on every target (and a non-finite value is the same one)
template <int kAgents>
unsigned step_chunks_until_an_attempt_ends(const LaneModel& m, LaneData& d, double* q) {
  for (;;) {
    unsigned ended = 0;
    for (std::size_t c = 0; c < kLanes; c += kChunk)
      if (any(mask_of(load(d.live, c)))) ended |= step_chunk<kAgents>(m, d, q, c);
    if (d.bad_lane >= 0) return 0;
    if (ended != 0) return ended;
  }
}

}  // namespace

unsigned step_until_an_attempt_ends(const LaneModel& m, LaneData& d, double* q) {
  // the thesis's agent counts unrolled where that is faster, and any other
  switch (m.agents) {
    case 1: return step_chunks_until_an_attempt_ends<1>(m, d, q);
    case 2: return step_chunks_until_an_attempt_ends<2>(m, d, q);
    case 4: return step_chunks_until_an_attempt_ends<4>(m, d, q);
    default: return step_chunks_until_an_attempt_ends<0>(m, d, q);
  }
}

}  // namespace swarmnav::lanes::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace swarmnav::lanes {

HWY_EXPORT(step_until_an_attempt_ends);

std::int64_t kernel_targets() { return simd::targets_here(); }

StepKernel step_kernel(std::int64_t target) {
  return HWY_DISPATCH_TABLE(step_until_an_attempt_ends)[simd::dispatch_index(target)];
}

}  // namespace swarmnav::lanes
#endif  // HWY_ONCE
