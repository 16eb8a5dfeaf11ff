// every parameter of an experiment, with its default and its meaning (docs/semantics.md: none is
// hidden in code). io reads and echoes them through visit_params, so this list is the one
// place a parameter is declared.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <utility>

#include "core/field_error.hpp"
#include "core/robot_def.hpp"
#include "learn/observation.hpp"
#include "learn/pheromone.hpp"
#include "learn/swarm.hpp"

namespace swarmnav {

enum class ScheduleKind { constant, linear, exponential };
enum class Exploration { epsilon_greedy, boltzmann };
enum class EnvKind { grid, physics, model };  // the exact cell model, robots in Bullet, or a calibrated P(s'|s,a)
enum class AlphaSchedule { constant, visits };
enum class XiBasis { attempts, arrivals };     // what the sigmoid of xi counts
enum class EvaluationMode { moving, frozen };  // moving obstacles in the greedy evaluation (docs/semantics.md §4)

// a value that may decay with the attempt index (0-based)
struct Schedule {
  ScheduleKind kind = ScheduleKind::constant;
  double start = 0.1;
  double final_value = 0.0;  // linear: reached after `attempts`; exponential: the floor
  double decay = 0.999;      // exponential: factor per attempt
  int attempts = 2500;       // linear: attempts to go from start to final_value

  double at(int attempt) const;
};

// WoLF-PHC's policy steps (Bowling & Veloso 2002): slow while winning, fast while losing
// (docs/algorithms.md "WoLF-PHC")
struct WolfParams {
  double delta_win = 0.01;
  double delta_lose = 0.04;
};

struct LearnParams {
  double alpha = 0.1;
  AlphaSchedule alpha_schedule = AlphaSchedule::constant;
  double gamma = 0.99;
  Exploration exploration = Exploration::epsilon_greedy;
  Schedule epsilon{ScheduleKind::linear, 0.3, 0.01, 0.999,
                   2000};  // docs/algorithms.md "Parameters and why the defaults"
  Schedule temperature{ScheduleKind::constant, 1.0, 0.05, 0.999, 2500};
  double q_init = 0.0;
  Observation observation = Observation::cell;  // what a state is (docs/semantics.md §2)
  double trace_decay = 0.0;  // lambda of SARSA(lambda) / Watkins's Q(lambda); 0: the thesis's one-step methods
  // Phe-Q / Phe-SARSA (docs/algorithms.md "Parameters and why the defaults")
  PheromoneParams pheromone;
  XiSchedule xi;
  XiBasis xi_of = XiBasis::attempts;
  AlphaSchedule phe_alpha_schedule = AlphaSchedule::constant;
  // Q-Swarm / SARSA-Swarm
  SwarmParams swarm;
  WolfParams wolf;
};

struct RunPlan {
  std::string algo = "all";  // a name, a comma-separated list, or "all"
  int agents = 1;
  int runs = 100;
  int attempts = 2500;
  int max_steps = 5000;
  int evaluate_every = 10;  // attempts between walks of the greedy policy: the evaluation curve (0: none)
  EvaluationMode evaluation = EvaluationMode::moving;
  int evaluation_rollouts = 10;  // moving obstacles moving: walks per run and goal cell after training
  bool start_spread = false;     // agent i on the i-th free cell in BFS order from the start (docs/semantics.md §6)
  std::uint64_t seed = 1;
  EnvKind env = EnvKind::grid;
  std::string robot;  // physics: a robot model file ("" = the built-in TurtleBot3 Burger)
  RobotNoise noise;   // physics: how the robots differ from their model file
  std::string model;  // model: a transition-model file written by `swarmnav calibrate`
};

struct ExperimentParams {
  RunPlan plan;
  LearnParams learn;
};

// limits that keep a run's memory and time sane; inputs beyond them are refused
inline constexpr int kMaxAgents = 64;
inline constexpr int kMaxRuns = 100'000;
inline constexpr int kMaxAttempts = 10'000'000;
inline constexpr int kMaxSteps = 100'000'000;
inline constexpr std::int64_t kMaxLoggedAttempts = 1LL << 28;  // runs × attempts × (agents + 1)

// the first parameter out of its own range, named as in the spec
std::optional<FieldError> validate_fields(const ExperimentParams& params);
// validate_fields, then the limits that tie parameters together (runs × attempts, env =
// model needs a model, Boltzmann needs a temperature)
std::optional<FieldError> validate(const ExperimentParams& params);

// names of enum values, as written in specs and summaries
template <class E>
struct EnumNames;
template <>
struct EnumNames<ScheduleKind> {
  static constexpr std::array<std::pair<std::string_view, ScheduleKind>, 3> values{
      {{"constant", ScheduleKind::constant},
       {"linear", ScheduleKind::linear},
       {"exponential", ScheduleKind::exponential}}};
};
template <>
struct EnumNames<Exploration> {
  static constexpr std::array<std::pair<std::string_view, Exploration>, 2> values{
      {{"epsilon_greedy", Exploration::epsilon_greedy}, {"boltzmann", Exploration::boltzmann}}};
};
template <>
struct EnumNames<EnvKind> {
  static constexpr std::array<std::pair<std::string_view, EnvKind>, 3> values{
      {{"grid", EnvKind::grid}, {"physics", EnvKind::physics}, {"model", EnvKind::model}}};
};
template <>
struct EnumNames<Localization> {
  static constexpr std::array<std::pair<std::string_view, Localization>, 4> values{
      {{"truth", Localization::truth},
       {"odometry", Localization::odometry},
       {"encoders", Localization::encoders},
       {"lidar", Localization::lidar}}};
};
template <>
struct EnumNames<XiBasis> {
  static constexpr std::array<std::pair<std::string_view, XiBasis>, 2> values{
      {{"attempts", XiBasis::attempts}, {"arrivals", XiBasis::arrivals}}};
};
template <>
struct EnumNames<SwarmScore> {
  static constexpr std::array<std::pair<std::string_view, SwarmScore>, 2> values{
      {{"greedy", SwarmScore::greedy}, {"attempt", SwarmScore::attempt}}};
};
template <>
struct EnumNames<SwarmDraw> {
  static constexpr std::array<std::pair<std::string_view, SwarmDraw>, 2> values{
      {{"per_exchange", SwarmDraw::per_exchange}, {"per_entry", SwarmDraw::per_entry}}};
};
template <>
struct EnumNames<Observation> {
  static constexpr std::array<std::pair<std::string_view, Observation>, 3> values{
      {{"cell", Observation::cell}, {"cell_goal", Observation::cell_goal}, {"cell_action", Observation::cell_action}}};
};
template <>
struct EnumNames<EvaluationMode> {
  static constexpr std::array<std::pair<std::string_view, EvaluationMode>, 2> values{
      {{"moving", EvaluationMode::moving}, {"frozen", EvaluationMode::frozen}}};
};
template <>
struct EnumNames<AlphaSchedule> {
  static constexpr std::array<std::pair<std::string_view, AlphaSchedule>, 2> values{
      {{"constant", AlphaSchedule::constant}, {"visits", AlphaSchedule::visits}}};
};

// an enum value's name, its value from a name, and the list of names ("a | b | c")
template <class E>
std::string_view enum_name(E value) {
  for (const auto& [name, v] : EnumNames<E>::values)
    if (v == value) return name;
  return "?";
}
template <class E>
bool enum_from(std::string_view text, E& out) {
  for (const auto& [name, value] : EnumNames<E>::values)
    if (name == text) return out = value, true;
  return false;
}
template <class E>
std::string enum_choices() {
  std::string s;
  for (const auto& [name, value] : EnumNames<E>::values) s += (s.empty() ? "" : " | ") + std::string(name);
  return s;
}

// the robot-noise parameters (a part of visit_params; calibrate accepts only these)
template <class Noise, class Visit>
void visit_noise_params(Noise& n, Visit&& visit) {
  visit("wheel_noise", n.wheel_noise,
        "physics: each wheel's speed scaled by 1 + n(t), n a Gauss-Markov process of this standard deviation");
  visit("wheel_noise_time", n.wheel_noise_time, "physics: the wheel noise's correlation time, s");
  visit("wheel_slip", n.wheel_slip,
        "physics: each wheel's friction scaled by 1 + u per attempt, u uniform with this standard deviation");
  visit("wheel_radius_error", n.wheel_radius_error,
        "physics: each wheel's true radius scaled by 1 + u per run, u uniform with this standard deviation");
  visit("track_error", n.track_error,
        "physics: the true track scaled by 1 + u per run, u uniform with this standard deviation");
  visit("gyro_noise", n.gyro_noise, "physics: the gyro's white noise, rad/s (std of a reading)");
  visit("gyro_bias", n.gyro_bias, "physics: the gyro's bias, rad/s (std, drawn per run)");
  visit("motor_torque", n.motor_torque, "physics: wheel motor torque limit, N m (0: the robot file's)");
  visit("motor_speed", n.motor_speed, "physics: top speed, m/s (0: the robot file's)");
  visit("localization", n.localization,
        "physics: truth (the engine's pose) | odometry (encoders + gyro) | encoders (wheel encoders alone) | lidar "
        "(odometry corrected by scans matched to the map)");
}

// calls visit(name, field, help) for every parameter, in the order summaries echo them
template <class Params, class Visit>
void visit_params(Params& p, Visit&& visit) {
  visit("algo", p.plan.algo, "algorithm name, comma-separated names, or all");
  visit("agents", p.plan.agents, "agents learning at once (independent learners)");
  visit("runs", p.plan.runs, "independent runs averaged into every curve");
  visit("attempts", p.plan.attempts, "attempts (episodes) per run, learning carried over");
  visit("max_steps", p.plan.max_steps, "step cap of one attempt");
  visit("evaluation", p.plan.evaluation,
        "moving obstacles in the greedy evaluation: moving (under their own streams) | frozen (at their start cells)");
  visit("evaluation_rollouts", p.plan.evaluation_rollouts,
        "moving obstacles moving: greedy walks per run and goal cell after training (the evaluation curve takes one)");
  visit("evaluate_every", p.plan.evaluate_every,
        "attempts between evaluations of every run's greedy policy, the evaluation curve (0: none)");
  visit("start_spread", p.plan.start_spread,
        "agent i starts on the i-th free cell in BFS order from the start (as agents_block places them); false: all on "
        "the start cell");
  visit("seed", p.plan.seed, "base seed; run r, stream k uses splitmix64(seed, r, k)");
  visit("env", p.plan.env, "grid (the exact cell model) | physics (robots in Bullet) | model (a calibrated P(s'|s,a))");
  visit("robot", p.plan.robot, "physics: robot model file, empty for the built-in TurtleBot3 Burger");
  visit("model", p.plan.model, "model: transition-model file written by swarmnav calibrate");
  visit_noise_params(p.plan.noise, visit);
  visit("alpha", p.learn.alpha, "learning rate (alpha_schedule = constant)");
  visit("alpha_schedule", p.learn.alpha_schedule, "constant | visits: 1/(1 + visits(s,a))");
  visit("gamma", p.learn.gamma, "discount factor");
  visit("q_init", p.learn.q_init, "initial value of every Q entry");
  visit("observation", p.learn.observation,
        "the state: cell (the thesis's) | cell_goal (and the goal's cell) | cell_action (and the previous action)");
  visit("trace_decay", p.learn.trace_decay,
        "lambda of the eligibility traces (replacing): SARSA(lambda), Watkins's Q(lambda); 0 = one-step");
  visit("exploration", p.learn.exploration, "epsilon_greedy | boltzmann");
  visit("epsilon", p.learn.epsilon.start, "exploration probability at attempt 0");
  visit("epsilon_schedule", p.learn.epsilon.kind, "constant | linear | exponential");
  visit("epsilon_final", p.learn.epsilon.final_value, "linear: value reached; exponential: floor");
  visit("epsilon_decay", p.learn.epsilon.decay, "exponential: factor per attempt");
  visit("epsilon_decay_attempts", p.learn.epsilon.attempts, "linear: attempts to reach epsilon_final");
  visit("temperature", p.learn.temperature.start, "Boltzmann temperature at attempt 0");
  visit("temperature_schedule", p.learn.temperature.kind, "constant | linear | exponential");
  visit("temperature_final", p.learn.temperature.final_value, "linear: value reached; exponential: floor");
  visit("temperature_decay", p.learn.temperature.decay, "exponential: factor per attempt");
  visit("temperature_decay_attempts", p.learn.temperature.attempts, "linear: attempts to reach temperature_final");
  visit("phe_max", p.learn.pheromone.max, "pheromone saturation Phi_max");
  visit("phe_search", p.learn.pheromone.search, "phi_s: deposit on each cell entered while searching");
  visit("phe_nest", p.learn.pheromone.nest, "phi_n: deposit on each cell of the loop-free path home");
  visit("phe_evaporation", p.learn.pheromone.evaporation, "fraction of pheromone lost per step");
  visit("phe_diffusion", p.learn.pheromone.diffusion, "fraction a cell shares with its free neighbours per step");
  visit("phe_alpha_schedule", p.learn.phe_alpha_schedule,
        "Phe-*: constant (alpha) | visits: 1/(1 + visits(s,a)) as in the thesis");
  visit("xi_max", p.learn.xi.max, "weight of the belief: xi = xi_max / (1 + exp(-(x - xi_midpoint) / xi_width))");
  visit("xi_midpoint", p.learn.xi.midpoint, "x at which xi is half its maximum");
  visit("xi_width", p.learn.xi.width, "width of the sigmoid of xi");
  visit("xi_of", p.learn.xi_of, "x counts attempts | arrivals (successful arrivals so far)");
  visit("swarm_every", p.learn.swarm.every, "attempts between swarm exchanges");
  visit("swarm_w", p.learn.swarm.w, "inertia W of the velocity");
  visit("swarm_c1", p.learn.swarm.c1, "C1, pull towards the personal best");
  visit("swarm_c2", p.learn.swarm.c2, "C2, pull towards the global best");
  visit("swarm_d", p.learn.swarm.d, "d of the score E = sum r_k d^(N-k)");
  visit("swarm_score", p.learn.swarm.score, "greedy (a greedy rollout) | attempt (the exploring attempt)");
  visit("swarm_draw", p.learn.swarm.draw, "R1, R2: per_exchange | per_entry");
  visit("wolf_delta_win", p.learn.wolf.delta_win, "WoLF-PHC: the policy step while winning (delta_w)");
  visit("wolf_delta_lose", p.learn.wolf.delta_lose, "WoLF-PHC: the policy step while losing (delta_l > delta_w)");
}

}  // namespace swarmnav
