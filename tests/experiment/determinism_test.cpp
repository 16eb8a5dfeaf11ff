// a stored hash of result bytes (Box2D's determinism test): any change to the dynamics, the
// learners, the random streams or the number format shows here. If a change is meant to
// alter results, say so in its commit and store the new hash.
#include <gtest/gtest.h>

#include <cstdint>
#include <string_view>

#include "../core/test_worlds.hpp"
#include "experiment/experiment.hpp"

using namespace swarmnav;

namespace {
std::uint64_t fnv1a(std::string_view bytes) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (unsigned char c : bytes) h = (h ^ c) * 0x100000001b3ULL;
  return h;
}
}  // namespace

TEST(Determinism, StoredHashOfAMovingObstacleRun) {
  // case II(b): moving obstacles draw from their own streams; two agents; every algorithm
  ExperimentParams p;
  p.plan.agents = 2;
  p.plan.runs = 3;
  p.plan.attempts = 150;
  p.plan.seed = 2026;
  const ResultsDoc doc = run_experiment(fixtures::thesis_world("case-2b"), "case-2b", p, {}, 2);
  const std::uint64_t h = fnv1a(curves_csv(doc) + agent_curves_csv(doc) + evaluation_csv(doc));
  EXPECT_EQ(h, 0x3535232665131f52ULL) << std::hex << "hash 0x" << h;
}
