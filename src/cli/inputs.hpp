// the inputs `run` and `validate` share: a world, a spec, --set and the shorthand flags
#pragma once

#include <CLI/CLI.hpp>

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/run_inputs.hpp"
#include "core/world_def.hpp"
#include "io/spec_json.hpp"

namespace swarmnav::cli {

struct InputOptions {
  std::string world;
  std::string spec;
  std::vector<std::string> settings;
  // flags are shorthands for --set name=value, applied last; kept as text so that one
  // parser (and one error message) serves the flag, the --set and the spec file
  struct Flag {
    std::string param, flag;
    std::optional<std::string> value;
  };
  std::vector<Flag> flags{{"algo", "--algo", {}},
                          {"agents", "--agents", {}},
                          {"runs", "--runs", {}},
                          {"attempts", "--attempts", {}},
                          {"max_steps", "--max-steps", {}},
                          {"seed", "--seed", {}},
                          {"env", "--env", {}},
                          {"robot", "--robot", {}},
                          {"model", "--model", {}},
                          {"wheel_noise", "--noise", {}},
                          {"localization", "--localization", {}}};
  int threads = 0;
  std::string swarm_preset;
};

void add_input_options(CLI::App* cmd, InputOptions& o);

struct Inputs {
  WorldDef world;
  std::string source;  // the world file, or the embedded default
  ParamSet set;        // applied and checked
  RunInputs files;     // the robot and transition model the parameters name
};

// everything read and checked before anything is written (the robot also when `with_robot`, for
// a command that drives robots whatever it trains on); throws InputError
Inputs read_inputs(const InputOptions& o, bool with_robot = false);

}  // namespace swarmnav::cli
