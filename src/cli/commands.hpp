// the subcommands of `swarmnav`; each registers its options and returns the exit status
#pragma once

#include <functional>

#include <CLI/CLI.hpp>

namespace swarmnav::cli {

inline constexpr int kOk = 0;
inline constexpr int kInternalError = 1;
inline constexpr int kBadInput = 2;
inline constexpr int kNumericalFailure = 3;  // a guard caught a NaN or an infinity

// registers the subcommand on `app`; `action` is set to the code to run when it is chosen
using Action = std::function<int()>;
void add_run(CLI::App& app, Action& action);
void add_solve(CLI::App& app, Action& action);
void add_check_world(CLI::App& app, Action& action);
void add_validate(CLI::App& app, Action& action);
void add_calibrate(CLI::App& app, Action& action);
void add_export(CLI::App& app, Action& action);
void add_render(CLI::App& app, Action& action);
void add_sweep(CLI::App& app, Action& action);
void add_report(CLI::App& app, Action& action);

}  // namespace swarmnav::cli
