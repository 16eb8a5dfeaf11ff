#include "cli/inputs.hpp"

#include <filesystem>
#include <utility>

#include "cli/commands.hpp"
#include "io/run_inputs.hpp"
#include "io/world_json.hpp"

namespace swarmnav::cli {

void add_input_options(CLI::App* cmd, InputOptions& o) {
  cmd->add_option("--world", o.world, "world file (default: thesis case I(a), built in)")->check(kPath);
  cmd->add_option("--spec", o.spec, "experiment spec: a JSON object of parameters")->check(kPath);
  cmd->add_option("--set", o.settings, "parameter override name=value (repeatable; see run --help-params)");
  auto& f = o.flags;
  cmd->add_option("--algo", f[0].value, "algorithm: q, sarsa, a comma-separated list, or all (default all)");
  cmd->add_option("--agents", f[1].value, "agents learning at once (default 1)");
  cmd->add_option("--runs", f[2].value, "independent runs averaged (default 100)");
  cmd->add_option("--attempts", f[3].value, "attempts per run (default 2500)");
  cmd->add_option("--max-steps", f[4].value, "step cap per attempt (default 5000)");
  cmd->add_option("--seed", f[5].value, "base seed (default 1)");
  cmd->add_option("--env", f[6].value,
                  "grid (the exact cell model, default), physics (robots in Bullet) or model (a calibrated P(s'|s,a))");
  cmd->add_option("--robot", f[7].value, "physics: robot model file (default: the built-in TurtleBot3 Burger)")
      ->check(kPath);
  cmd->add_option("--model", f[8].value, "model: transition-model file written by swarmnav calibrate")->check(kPath);
  cmd->add_option("--noise", f[9].value, "physics: wheel-speed noise, the wheel_noise parameter (default 0)");
  cmd->add_option(
      "--localization", f[10].value,
      "physics: truth (default) | odometry (encoders + gyro) | encoders | lidar (odometry + scans matched to the map)");
  cmd->add_option("--threads", o.threads, "worker threads, 0 for every core (default 0)")->check(CLI::Range(0, 1024));
  cmd->add_option("--swarm-preset", o.swarm_preset, "swarm settings: default | literature (applied first)");
}

std::string output_path(const std::string& given, const std::string& fallback) {
  std::string path = std::filesystem::path(given.empty() ? fallback : given).lexically_normal().string();
  while (path.size() > 1 && path.back() == '/') path.pop_back();
  return path;
}

Inputs read_inputs(const InputOptions& o, bool with_robot) {
  Inputs in;
  LoadedWorld loaded = load_world_or_default(o.world);
  in.world = std::move(loaded.world);
  in.source = std::move(loaded.source);
  if (!o.swarm_preset.empty()) in.set.apply_swarm_preset(o.swarm_preset, "--swarm-preset");
  if (!o.spec.empty()) in.set.apply_spec_file(o.spec);
  for (const std::string& s : o.settings) in.set.apply_setting(s, "--set");
  for (const InputOptions::Flag& f : o.flags)
    if (f.value) in.set.apply_setting(f.param + "=" + *f.value, f.flag);
  in.set.check();
  in.files = load_run_inputs(in.set.params.plan, in.world, in.source, with_robot);
  return in;
}

}  // namespace swarmnav::cli
