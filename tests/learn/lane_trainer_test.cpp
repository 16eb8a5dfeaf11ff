#include "learn/lane_trainer.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <limits>
#include <numeric>

#include "../core/test_worlds.hpp"
#include "core/rng.hpp"
#include "learn/lane_data.hpp"
#include "learn/trainer.hpp"

using namespace swarmnav;

namespace {

constexpr int kFieldEvery = 25;     // run 0's pheromone field, recorded every 25 attempts
constexpr int kEvaluateEvery = 10;  // every run's evaluation curve, a point every 10 attempts

// Trainer<GridEnv>'s log and tables of one run: what a lane must reproduce byte for byte
LaneRun scalar_run(const GridModel& m, const AlgorithmDef& algo, const LearnParams& p, int agents, int run,
                   int attempts, int max_steps, std::uint64_t seed) {
  GridEnv env(m, agents, seed, static_cast<std::uint64_t>(run)), probe = env;
  Trainer<GridEnv> t(algo, p, agents, m, seed, static_cast<std::uint64_t>(run));
  LaneRun out;
  RunLog walked;
  t.train(env, attempts, max_steps, out.log, run == 0 ? kFieldEvery : 0, nullptr, [&](int k) {
    if (!evaluates_after(k, kEvaluateEvery)) return;
    greedy_evaluation(probe, t.tables(), max_steps, walked);
    out.log.evaluation.push_back(evaluation_point(walked));
  });
  out.tables.assign(t.tables().begin(), t.tables().end());
  return out;
}

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

void expect_same(const LaneRun& lane, const LaneRun& scalar, const std::string& what) {
  EXPECT_EQ(lane.log.makespan, scalar.log.makespan) << what;
  EXPECT_EQ(lane.log.agent_length, scalar.log.agent_length) << what;
  EXPECT_EQ(lane.log.agent_steps, scalar.log.agent_steps) << what;
  EXPECT_EQ(lane.log.evaluation, scalar.log.evaluation) << what;
  EXPECT_EQ(lane.log.evaluation.size(), static_cast<std::size_t>(lane.log.makespan.size() / kEvaluateEvery)) << what;
  EXPECT_TRUE(same_bits(lane.log.q_abs_max, scalar.log.q_abs_max)) << what;
  EXPECT_TRUE(same_bits(lane.log.cohesion_sum, scalar.log.cohesion_sum)) << what;
  EXPECT_EQ(lane.log.cohesion_steps, scalar.log.cohesion_steps) << what;
  ASSERT_EQ(lane.log.pheromone.size(), scalar.log.pheromone.size()) << what;
  for (std::size_t k = 0; k < lane.log.pheromone.size(); ++k) {
    const auto &a = lane.log.pheromone[k].level, &b = scalar.log.pheromone[k].level;
    EXPECT_EQ(lane.log.pheromone[k].attempt, scalar.log.pheromone[k].attempt) << what;
    ASSERT_EQ(a.size(), b.size()) << what;
    EXPECT_EQ(std::memcmp(a.data(), b.data(), a.size() * sizeof(float)), 0) << what << ", field at snapshot " << k;
  }
  ASSERT_EQ(lane.tables.size(), scalar.tables.size()) << what;
  for (std::size_t i = 0; i < lane.tables.size(); ++i)
    EXPECT_EQ(std::memcmp(lane.tables[i].q.data(), scalar.tables[i].q.data(), lane.tables[i].q.size() * sizeof(double)),
              0)
        << what << ", agent " << i;
}

// every run of `runs` trained in lanes on `target` against the same run trained by Trainer
void expect_lanes_match(SimdTarget target, const GridModel& m, const char* algo, const LearnParams& p, int agents,
                        const std::vector<int>& runs, int attempts, int max_steps, const std::string& what,
                        std::uint64_t seed = 7) {
  const AlgorithmDef& def = *find_algorithm(algo);
  const std::vector<LaneRun> lanes =
      train_in_lanes(m, def, p, agents, seed, runs, attempts, max_steps, nullptr, kFieldEvery, kEvaluateEvery, target);
  ASSERT_EQ(lanes.size(), runs.size()) << what;
  for (std::size_t r = 0; r < runs.size(); ++r)
    expect_same(lanes[r], scalar_run(m, def, p, agents, runs[r], attempts, max_steps, seed),
                what + " " + algo + ", " + std::to_string(agents) + " agents, run " + std::to_string(runs[r]));
}

// splitmix64 undone, step by step (each of its steps is a bijection)
std::uint64_t inverse_of_odd(std::uint64_t a) {
  std::uint64_t x = a;  // Newton's iteration: each doubles the bits that are right
  for (int i = 0; i < 6; ++i) x *= 2 - a * x;
  return x;
}
std::uint64_t undo_xorshift(std::uint64_t y, int k) {  // y = x ^ (x >> k)
  std::uint64_t x = y;
  for (int bits = k; bits < 64; bits += k) x = y ^ (x >> k);
  return x;
}
std::uint64_t undo_splitmix64(std::uint64_t z) {
  std::uint64_t x = undo_xorshift(z, 31) * inverse_of_odd(0x94d049bb133111ebULL);
  x = undo_xorshift(x, 27) * inverse_of_odd(0xbf58476d1ce4e5b9ULL);
  return undo_xorshift(x, 30) - 0x9e3779b97f4a7c15ULL;
}

// a seed whose stream `stream_id` of run `run` first draws `draw` (Rng's output is rotl(s1 5,
// 7) 9 of its second word, s1 = splitmix64(s0), s0 = splitmix64(the stream's seed))
std::uint64_t seed_drawing_first(std::uint64_t draw, std::uint64_t run, std::uint64_t stream_id) {
  const std::uint64_t rotated = draw * inverse_of_odd(9);
  const std::uint64_t s1 = ((rotated >> 7) | (rotated << 57)) * inverse_of_odd(5);
  const std::uint64_t stream_seed = undo_splitmix64(undo_splitmix64(s1));
  return undo_splitmix64(undo_splitmix64(undo_splitmix64(stream_seed) ^ stream_id) ^ run);
}

// each lane test runs once per SIMD target this CPU has (on an AVX-512 machine: all of them)
class LaneTrainerOn : public ::testing::TestWithParam<SimdTarget> {};
std::string target_name(const ::testing::TestParamInfo<SimdTarget>& info) {
  return std::string(simd_target_name(info.param));
}

}  // namespace

TEST(LaneTrainer, TakesTheConfigurationsItImplementsOnly) {
  const GridModel fixed = GridModel::build(fixtures::thesis_world("case-1a"));
  const GridModel movers = GridModel::build(fixtures::thesis_world("case-4b"));
  LearnParams p;
  EXPECT_TRUE(lane_trainer_supports(fixed, *find_algorithm("q"), p, 1));
  EXPECT_TRUE(lane_trainer_supports(movers, *find_algorithm("sarsa"), p, 4));
  EXPECT_TRUE(lane_trainer_supports(fixed, *find_algorithm("phe-sarsa"), p, 1));
  EXPECT_TRUE(lane_trainer_supports(fixed, *find_algorithm("phe-q"), p, 2));
  EXPECT_FALSE(lane_trainer_supports(fixed, *find_algorithm("phe-q"), p, 4));  // slower in lanes
  EXPECT_TRUE(lane_trainer_supports(fixed, *find_algorithm("q-swarm"), p, 2));
  EXPECT_FALSE(lane_trainer_supports(fixed, *find_algorithm("ffq"), p, 2));
  EXPECT_FALSE(lane_trainer_supports(fixed, *find_algorithm("q"), p, 9));
  p.alpha_schedule = AlphaSchedule::visits;
  EXPECT_FALSE(lane_trainer_supports(fixed, *find_algorithm("q"), p, 1));
  p = {};
  p.phe_alpha_schedule = AlphaSchedule::visits;
  EXPECT_TRUE(lane_trainer_supports(fixed, *find_algorithm("sarsa"), p, 1));
  EXPECT_FALSE(lane_trainer_supports(fixed, *find_algorithm("phe-sarsa"), p, 1));
  p = {};
  p.exploration = Exploration::boltzmann;
  EXPECT_FALSE(lane_trainer_supports(fixed, *find_algorithm("sarsa"), p, 1));
}

TEST_P(LaneTrainerOn, EveryRunIsTrainersRunByteForByte) {
  // every kind of case (fixed goal, goal per attempt, moving obstacles), both targets with
  // and without pheromone, 1, 2 and 4 agents; 11 runs, so that lanes take a second run and
  // some lanes idle at the end (run 0 records its field); a short cap so that attempts both
  // arrive and hit it
  const std::vector<int> runs = [] {
    std::vector<int> r(11);
    std::iota(r.begin(), r.end(), 0);
    return r;
  }();
  for (const char* world : {"case-1b", "case-3a", "case-4b"}) {
    const GridModel m = GridModel::build(fixtures::thesis_world(world));
    for (const char* name : {"q", "sarsa", "phe-q", "phe-sarsa", "q-swarm", "sarsa-swarm", "phe-sarsa-swarm"})
      for (int agents : {1, 2, 4}) {
        const AlgorithmDef& algo = *find_algorithm(name);
        if (agents < algo.min_agents) continue;
        expect_lanes_match(GetParam(), m, name, {}, agents, runs, 120, 400, world);
      }
  }
}

// Lemire's method rejects a draw for n = 3 when its top 32 bits are 0 (once in 2^32); the
// lanes leave such a lane's stream where it was and redo the draw with Rng. A seed made so that
// run 3's first obstacle draws such a value first, from a start with three moves open
TEST_P(LaneTrainerOn, AnObstaclesRejectedDrawIsRedoneAsRngDoesIt) {
  WorldDef world = fixtures::thesis_world("case-4b");
  world.moving_obstacles[0].start = {5, 1};  // its region's bottom edge, middle: up, left, right open
  const GridModel m = GridModel::build(world);
  const std::uint64_t seed = seed_drawing_first(0x12345678u, 3, stream::obstacle(0));
  Rng probe = stream_rng(seed, 3, stream::obstacle(0));
  const std::uint64_t first = probe.next();
  ASSERT_EQ(first, 0x12345678u);
  ASSERT_EQ(((first >> 32) * 3) & 0xffffffffu, 0u);  // rejected: Rng::below(3) draws again
  for (const char* name : {"sarsa", "q"})
    expect_lanes_match(GetParam(), m, name, {}, 1, {0, 1, 2, 3, 4, 5, 6, 7, 8}, 6, 300, "rejected draw", seed);
}

TEST_P(LaneTrainerOn, FewerRunsThanLanesLeaveTheRestIdle) {
  // three runs: five lanes never take one (their gathers must still read valid memory)
  const GridModel m = GridModel::build(fixtures::thesis_world("case-4a"));
  const std::vector<int> runs = {0, 1, 2};
  for (const char* name : {"sarsa", "phe-sarsa"})
    expect_lanes_match(GetParam(), m, name, {}, 2, runs, 60, 300, "case-4a");
}

TEST_P(LaneTrainerOn, SwarmScoredByItsAttemptsAndDrawnPerEntry) {
  // the swarm's other settings: E of the attempt just made, R1 and R2 per Q entry
  const GridModel m = GridModel::build(fixtures::thesis_world("case-3b"));
  LearnParams p;
  p.swarm.score = SwarmScore::attempt;
  p.swarm.draw = SwarmDraw::per_entry;
  p.swarm.every = 3;
  const std::vector<int> runs = {0, 1, 2, 3, 4, 5, 6, 7, 8};
  for (const char* name : {"q-swarm", "sarsa-swarm"})
    expect_lanes_match(GetParam(), m, name, p, 2, runs, 80, 300, "case-3b");
}

TEST_P(LaneTrainerOn, GridsTooLargeForTheBitBoardsUseTheTables) {
  // case IV(b) on a 12 x 12 grid: 144 cells, 576 moves, more than a register's 512 bits
  WorldDef w = fixtures::thesis_world("case-4b");
  w.size = 12;
  const GridModel m = GridModel::build(w);
  const std::vector<int> runs = {0, 1, 2, 3, 4, 5, 6, 7, 8};
  for (const char* name : {"q", "phe-sarsa"})
    expect_lanes_match(GetParam(), m, name, {}, 2, runs, 60, 400, "case-4b 12 x 12");
}

TEST_P(LaneTrainerOn, SpreadStartsAreTrainersToo) {
  // start_spread: each agent of a lane on its own start cell
  GridModel m = GridModel::build(fixtures::thesis_world("case-3a"));
  m.spread_starts = true;
  const std::vector<int> runs = {0, 1, 2, 3, 4, 5, 6, 7, 8};
  for (const char* name : {"sarsa", "phe-sarsa", "q-swarm"})
    expect_lanes_match(GetParam(), m, name, {}, 4, runs, 60, 300, "case-3a spread");
}

INSTANTIATE_TEST_SUITE_P(EveryTarget, LaneTrainerOn, ::testing::ValuesIn(simd_targets_here()), target_name);

// the lanes test exploration on the draw's integer bits: the same answer as uniform01() <
// epsilon for every draw, checked at the threshold's edges and on random draws
TEST(LaneTrainer, ExplorationThresholdDecidesAsUniform01) {
  Rng pick(11);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  std::vector<double> epsilons = {0.0,    -0.0,      -0.25,     1.0,         0.5, 0.1, 0.05,
                                  1e-300, 0x1.0p-53, 0x1.8p-53, 0.999999999, 1.5, nan};
  for (int k = 0; k < 200; ++k) epsilons.push_back(pick.uniform01());
  constexpr std::int64_t kTop = std::int64_t{1} << 53;  // X = draw >> 11 is below this
  for (double eps : epsilons) {
    const std::int64_t t = lanes::explore_below(eps);
    std::vector<std::int64_t> xs = {0, 1, kTop - 1, t - 2, t - 1, t, t + 1};
    for (int k = 0; k < 50; ++k) xs.push_back(static_cast<std::int64_t>(pick.next() >> 11));
    for (std::int64_t x : xs) {
      if (x < 0 || x >= kTop) continue;
      EXPECT_EQ(static_cast<double>(x) * 0x1.0p-53 < eps, x < t) << "epsilon " << eps << ", X " << x;
    }
  }
}

TEST(LaneTrainer, EveryTargetThisCpuRunsIsTested) {
  // the portable target always, last; `best` is the first
  const std::vector<SimdTarget> here = simd_targets_here();
  ASSERT_FALSE(here.empty());
  EXPECT_EQ(here.back(), SimdTarget::portable);
  EXPECT_EQ(resolve_simd_target(SimdTarget::best), here.front());
  for (SimdTarget t : here) EXPECT_EQ(parse_simd_target(simd_target_name(t)), t);
  EXPECT_EQ(parse_simd_target("avx"), std::nullopt);
}

TEST(LaneTrainer, LanesAreTakenWhereTheyPayOff) {
  // the measured choice (bench/RESULTS.md "Lanes on every target"), for a CPU that has the target
  const std::vector<SimdTarget> here = simd_targets_here();
  const auto has = [&](SimdTarget t) { return std::find(here.begin(), here.end(), t) != here.end(); };
  const AlgorithmDef &sarsa = *find_algorithm("sarsa"), &phe_sarsa = *find_algorithm("phe-sarsa");
  if (has(SimdTarget::avx512)) {
    for (int agents : {1, 2, 4, 8}) {
      EXPECT_TRUE(lanes_pay_off(SimdTarget::avx512, sarsa, agents)) << agents;
      EXPECT_TRUE(lanes_pay_off(SimdTarget::avx512, phe_sarsa, agents)) << agents;
    }
  }
  if (has(SimdTarget::avx2)) {
    for (int agents : {1, 2, 4}) EXPECT_TRUE(lanes_pay_off(SimdTarget::avx2, sarsa, agents)) << agents;
    for (int agents : {1, 2}) EXPECT_TRUE(lanes_pay_off(SimdTarget::avx2, phe_sarsa, agents)) << agents;
    EXPECT_FALSE(lanes_pay_off(SimdTarget::avx2, phe_sarsa, 4));
    EXPECT_FALSE(lanes_pay_off(SimdTarget::avx2, sarsa, 8));
  }
  for (int agents : {1, 4}) {
    EXPECT_FALSE(lanes_pay_off(SimdTarget::sse4, sarsa, agents));
    EXPECT_FALSE(lanes_pay_off(SimdTarget::portable, sarsa, agents));
  }
  // lane units: whole loads of eight, as few as keep the threads busy
  EXPECT_EQ(lane_unit_runs(100, 2), 56u);
  EXPECT_EQ(lane_unit_runs(100, 1), 104u);
  EXPECT_EQ(lane_unit_runs(3, 4), 8u);
}
