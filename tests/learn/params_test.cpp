#include "learn/params.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace swarmnav;

TEST(Schedule, ConstantLinearExponentialByHand) {
  EXPECT_DOUBLE_EQ((Schedule{ScheduleKind::constant, 0.3, 0.0, 0.5, 10}.at(99)), 0.3);
  const Schedule lin{ScheduleKind::linear, 0.3, 0.01, 0.999, 2000};
  EXPECT_DOUBLE_EQ(lin.at(0), 0.3);
  EXPECT_NEAR(lin.at(1000), 0.155, 1e-12);
  EXPECT_DOUBLE_EQ(lin.at(2000), 0.01);
  EXPECT_DOUBLE_EQ(lin.at(2499), 0.01);
  const Schedule exp{ScheduleKind::exponential, 1.0, 0.1, 0.5, 0};
  EXPECT_DOUBLE_EQ(exp.at(2), 0.25);
  EXPECT_DOUBLE_EQ(exp.at(10), 0.1);  // the floor
}

TEST(Params, DefaultsAreValidAndTheThesisSizes) {
  const ExperimentParams p;
  EXPECT_FALSE(validate(p).has_value());
  EXPECT_EQ(p.plan.runs, 100);
  EXPECT_EQ(p.plan.attempts, 2500);
  EXPECT_EQ(p.plan.max_steps, 5000);
}

TEST(Params, OutOfRangeValuesNameTheirField) {
  auto field = [](auto change) {
    ExperimentParams p;
    change(p);
    const auto e = validate(p);
    return e ? e->field : std::string("(valid)");
  };
  EXPECT_EQ(field([](ExperimentParams& p) { p.plan.runs = 0; }), "runs");
  EXPECT_EQ(field([](ExperimentParams& p) { p.plan.agents = 65; }), "agents");
  EXPECT_EQ(field([](ExperimentParams& p) { p.plan.max_steps = -1; }), "max_steps");
  EXPECT_EQ(field([](ExperimentParams& p) { p.learn.alpha = 0.0; }), "alpha");
  EXPECT_EQ(field([](ExperimentParams& p) { p.learn.gamma = 1.0; }), "gamma");
  EXPECT_EQ(field([](ExperimentParams& p) { p.learn.epsilon.start = std::nan(""); }), "epsilon");
  EXPECT_EQ(field([](ExperimentParams& p) { p.learn.epsilon.decay = 0.0; }), "epsilon_decay");
  EXPECT_EQ(field([](ExperimentParams& p) { p.plan.runs = 100000, p.plan.attempts = 10000000; }), "runs");
}
