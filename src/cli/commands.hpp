// the subcommands of `swarmnav`; each registers its options and returns the exit status
#pragma once

#include <CLI/CLI.hpp>

#include <functional>

#include "cli/interrupt.hpp"

namespace swarmnav::cli {

inline constexpr int kOk = 0;
inline constexpr int kInternalError = 1;
inline constexpr int kBadInput = 2;
inline constexpr int kNumericalFailure = 3;  // a guard caught a NaN or an infinity

// every option naming a file or folder: an empty one ("--world ''") is refused, not read as
// "not given" (which would mean the built-in world, or the default folder)
inline const CLI::Validator kPath(
    [](std::string& path) { return path.empty() ? std::string("must not be empty") : std::string(); }, "PATH");

// the output path a command writes: `given` (--out), else `fallback`, with '.' and '..' taken
// by their text ("x/../out" is "out": no folder x is made on the way) and no trailing '/'
std::string output_path(const std::string& given, const std::string& fallback);

// a chosen subcommand: its code, given the process's one signal stop (installed before the
// command line is read) to poll; returns the exit status
using Command = std::function<int(const SignalStop&)>;
// registers the subcommand on `app`; `command` is set to its code when it is chosen
void add_run(CLI::App& app, Command& command);
void add_solve(CLI::App& app, Command& command);
void add_check_world(CLI::App& app, Command& command);
void add_validate(CLI::App& app, Command& command);
void add_calibrate(CLI::App& app, Command& command);
void add_export(CLI::App& app, Command& command);
void add_render(CLI::App& app, Command& command);
void add_sweep(CLI::App& app, Command& command);
void add_report(CLI::App& app, Command& command);
void add_tune(CLI::App& app, Command& command);

}  // namespace swarmnav::cli
