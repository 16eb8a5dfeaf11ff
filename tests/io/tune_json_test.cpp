// tuning specs read: the shipped one, the parameters of a point, the defaults, the record
#include "io/tune_json.hpp"

#include <gtest/gtest.h>

#include "io/input_error.hpp"

namespace swarmnav {
namespace {

const std::string kExperiments = std::string(SWARMNAV_WORLDS_DIR) + "/../experiments/";

TEST(TuneJson, TheShippedSpecReadsAsDocumented) {
  const TuneSpec spec = load_tune(kExperiments + "tune-sarsa-1a.json");
  EXPECT_EQ(spec.name, "tune-sarsa-1a");
  EXPECT_EQ(spec.parameters.params.plan.algo, "sarsa");
  ASSERT_EQ(spec.tuning.space.size(), 3u);
  EXPECT_EQ(spec.tuning.space[0].name, "alpha");
  EXPECT_EQ(spec.tuning.space[0].scale, tune::Scale::log);
  EXPECT_FALSE(spec.tuning.space[0].integer);
  EXPECT_TRUE(spec.tuning.space[2].integer);  // epsilon_decay_attempts counts attempts
  EXPECT_EQ(spec.objective, TuneObjective::attempts_to_converge);
  EXPECT_EQ(spec.tuning.budget, 30);
  EXPECT_EQ(spec.rescore_seed, 1000004u);
  EXPECT_EQ(spec.rescore_runs, 100);
  // the spec's own values of the searched parameters: the defaults of swarmnav run
  EXPECT_EQ(default_values(spec), (std::vector<double>{0.1, 0.3, 2000.0}));
  const ExperimentParams at = params_at(spec, {0.5, 0.05, 300.0});
  EXPECT_EQ(at.learn.alpha, 0.5);
  EXPECT_EQ(at.learn.epsilon.start, 0.05);
  EXPECT_EQ(at.learn.epsilon.attempts, 300);
  EXPECT_EQ(at.plan.runs, 20);
}

TEST(TuneJson, TheRecordChangesWithTheSpecAndItsWorlds) {
  const std::string world = std::string(SWARMNAV_WORLDS_DIR) + "/case-1a.json";
  const auto text = [&](const std::string& budget) {
    return R"({"name": "t", "algorithm": "q", "worlds": [")" + world +
           R"("], "search": {"alpha": {"min": 0.1, "max": 0.5}}, "budget": )" + budget + "}";
  };
  const TuneSpec a = parse_tune(text("5"), "t.json", "."), b = parse_tune(text("6"), "t.json", ".");
  EXPECT_NE(a.canonical, b.canonical);
  EXPECT_EQ(a.canonical, parse_tune(text("5"), "other.json", ".").canonical);
  EXPECT_THROW(parse_tune(text("0"), "t.json", "."), InputError);
}

}  // namespace
}  // namespace swarmnav
