#include "learn/params.hpp"

#include <algorithm>
#include <cmath>

#include "core/numerical_error.hpp"

namespace swarmnav {

double Schedule::at(int attempt) const {
  switch (kind) {
    case ScheduleKind::constant: return start;
    case ScheduleKind::linear: {
      if (attempts <= 0 || attempt >= attempts) return final_value;
      const double t = static_cast<double>(attempt) / attempts;
      return start + (final_value - start) * t;
    }
    case ScheduleKind::exponential: return std::max(final_value, start * std::pow(decay, attempt));
  }
  return start;
}

namespace {

std::optional<FieldError> count_in(const char* name, long long value, long long max) {
  if (value < 1 || value > max)
    return FieldError{name,
                      "must be an integer in [1, " + std::to_string(max) + "] (got " + std::to_string(value) + ")"};
  return std::nullopt;
}

std::optional<FieldError> real_in(const char* name, double value, double lo, double hi, bool open_hi = false) {
  const bool ok = std::isfinite(value) && value >= lo && (open_hi ? value < hi : value <= hi);
  if (!ok)
    return FieldError{name, "must be a finite number in [" + number_text(lo) + ", " + number_text(hi) +
                                (open_hi ? ")" : "]") + " (got " + number_text(value) + ")"};
  return std::nullopt;
}

std::optional<FieldError> check_schedule(const std::string& name, const Schedule& s, double hi) {
  if (auto e = real_in(name.c_str(), s.start, 0.0, hi)) return e;
  if (auto e = real_in((name + "_final").c_str(), s.final_value, 0.0, hi)) return e;
  if (auto e = real_in((name + "_decay").c_str(), s.decay, 0.0, 1.0)) return e;
  if (s.decay <= 0.0) return FieldError{name + "_decay", "must be > 0"};
  if (auto e = count_in((name + "_decay_attempts").c_str(), s.attempts, kMaxAttempts)) return e;
  return std::nullopt;
}

}  // namespace

std::optional<FieldError> validate_fields(const ExperimentParams& p) {
  if (p.plan.algo.empty()) return FieldError{"algo", "must name an algorithm or be all"};
  if (auto e = count_in("agents", p.plan.agents, kMaxAgents)) return e;
  if (auto e = count_in("runs", p.plan.runs, kMaxRuns)) return e;
  if (auto e = count_in("attempts", p.plan.attempts, kMaxAttempts)) return e;
  if (auto e = count_in("max_steps", p.plan.max_steps, kMaxSteps)) return e;
  if (auto e = count_in("evaluation_rollouts", p.plan.evaluation_rollouts, 10'000)) return e;
  if (p.plan.evaluate_every < 0 || p.plan.evaluate_every > kMaxAttempts)
    return FieldError{"evaluate_every", "must be an integer in [0, " + std::to_string(kMaxAttempts) + "] (got " +
                                            std::to_string(p.plan.evaluate_every) + ")"};
  const RobotNoise& noise = p.plan.noise;
  if (auto e = real_in("wheel_noise", noise.wheel_noise, 0.0, 0.5)) return e;
  if (auto e = real_in("wheel_slip", noise.wheel_slip, 0.0, 0.5)) return e;
  if (auto e = real_in("wheel_radius_error", noise.wheel_radius_error, 0.0, 0.2)) return e;
  if (auto e = real_in("wheel_noise_time", noise.wheel_noise_time, 0.01, 1000.0)) return e;
  if (auto e = real_in("track_error", noise.track_error, 0.0, 0.2)) return e;
  if (auto e = real_in("gyro_noise", noise.gyro_noise, 0.0, 10.0)) return e;
  if (auto e = real_in("gyro_bias", noise.gyro_bias, 0.0, 1.0)) return e;
  if (auto e = real_in("motor_torque", noise.motor_torque, 0.0, 1000.0)) return e;
  if (auto e = real_in("motor_speed", noise.motor_speed, 0.0, 1000.0)) return e;
  const LearnParams& l = p.learn;
  if (auto e = real_in("alpha", l.alpha, 0.0, 1.0)) return e;
  if (l.alpha <= 0.0) return FieldError{"alpha", "must be > 0"};
  if (auto e = real_in("gamma", l.gamma, 0.0, 1.0, true)) return e;
  if (auto e = real_in("q_init", l.q_init, -1e6, 1e6)) return e;
  if (auto e = real_in("trace_decay", l.trace_decay, 0.0, 1.0)) return e;
  if (auto e = check_schedule("epsilon", l.epsilon, 1.0)) return e;
  if (auto e = check_schedule("temperature", l.temperature, 1e9)) return e;
  const PheromoneParams& f = l.pheromone;
  if (auto e = real_in("phe_max", f.max, 0.0, 1e9)) return e;
  // a smaller cap would leave the field's levels subnormal, and its ratios not finite
  if (f.max < 1e-6) return FieldError{"phe_max", "must be at least 1e-06 (got " + number_text(f.max) + ")"};
  if (auto e = real_in("phe_search", f.search, 0.0, 1e9)) return e;
  if (auto e = real_in("phe_nest", f.nest, 0.0, 1e9)) return e;
  if (auto e = real_in("phe_evaporation", f.evaporation, 0.0, 1.0)) return e;
  if (auto e = real_in("phe_diffusion", f.diffusion, 0.0, 1.0)) return e;
  if (auto e = real_in("xi_max", l.xi.max, 0.0, 1e6)) return e;
  if (auto e = real_in("xi_midpoint", l.xi.midpoint, -1e9, 1e9)) return e;
  if (auto e = real_in("xi_width", l.xi.width, 0.0, 1e9)) return e;
  if (l.xi.width <= 0.0) return FieldError{"xi_width", "must be > 0"};
  const SwarmParams& w = l.swarm;
  if (auto e = count_in("swarm_every", w.every, kMaxAttempts)) return e;
  if (auto e = real_in("swarm_w", w.w, -10.0, 10.0)) return e;
  if (auto e = real_in("swarm_c1", w.c1, 0.0, 100.0)) return e;
  if (auto e = real_in("swarm_c2", w.c2, 0.0, 100.0)) return e;
  if (auto e = real_in("swarm_d", w.d, 0.0, 1.0)) return e;
  if (auto e = real_in("wolf_delta_win", l.wolf.delta_win, 0.0, 1.0)) return e;
  if (auto e = real_in("wolf_delta_lose", l.wolf.delta_lose, 0.0, 1.0)) return e;
  if (!(l.wolf.delta_win > 0.0 && l.wolf.delta_win < l.wolf.delta_lose))
    return FieldError{"wolf_delta_win", "must be > 0 and below wolf_delta_lose (got " + number_text(l.wolf.delta_win) +
                                            " and " + number_text(l.wolf.delta_lose) + ")"};
  return std::nullopt;
}

std::optional<FieldError> validate(const ExperimentParams& p) {
  if (auto e = validate_fields(p)) return e;
  const std::int64_t logged = static_cast<std::int64_t>(p.plan.runs) * p.plan.attempts * (p.plan.agents + 1);
  if (logged > kMaxLoggedAttempts)
    return FieldError{"runs", "runs × attempts × (agents + 1) = " + std::to_string(logged) + " exceeds the limit " +
                                  std::to_string(kMaxLoggedAttempts) + " of logged attempt lengths"};
  if (p.plan.env == EnvKind::model && p.plan.model.empty())
    return FieldError{"model", "env = model needs a transition-model file (--model FILE, from swarmnav calibrate)"};
  const LearnParams& l = p.learn;
  if (l.exploration == Exploration::boltzmann && (l.temperature.start <= 0.0 || l.temperature.final_value <= 0.0))
    return FieldError{"temperature", "Boltzmann exploration needs a temperature > 0 at every attempt"};
  return std::nullopt;
}

}  // namespace swarmnav
