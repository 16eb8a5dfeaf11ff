// swarmnav: the command line. Exit status 0 ok, 2 bad input, 3 a numerical failure (a NaN or
// an infinity the guards caught), 1 any other internal failure; 130/143 after SIGINT/SIGTERM.
#include <cstdio>
#include <exception>
#include <iostream>

#include "cli/commands.hpp"
#include "cli/interrupt.hpp"
#include "core/field_error.hpp"
#include "core/numerical_error.hpp"
#include "core/stop.hpp"
#include "io/input_error.hpp"

// before the shared libraries' constructors: a signal at any moment of the start is a clean
// stop. Not in sanitizer builds: their runtimes (shared libraries) must initialise before
// anything calls the sigaction they intercept; there main() installs the handlers
#if !defined(__SANITIZE_ADDRESS__) && !defined(__SANITIZE_THREAD__)
extern "C" void swarmnav_preinit(int, char**, char**) { swarmnav::cli::install_signal_handlers(); }
__attribute__((section(".preinit_array"), used)) static void (*const preinit)(int, char**, char**) = swarmnav_preinit;
#endif

int main(int argc, char** argv) {
  using namespace swarmnav;
  const cli::SignalStop stop;  // the handlers the start installed, and the flag they set
  CLI::App app{"swarmnav: swarm and pheromone reinforcement learning for robot path search"};
  app.set_version_flag("--version", std::string("swarmnav ") + SWARMNAV_VERSION);
  app.require_subcommand(1);
  cli::Command command;
  cli::add_run(app, command);
  cli::add_solve(app, command);
  cli::add_check_world(app, command);
  cli::add_validate(app, command);
  cli::add_calibrate(app, command);
  cli::add_export(app, command);
  cli::add_render(app, command);
  cli::add_sweep(app, command);
  cli::add_report(app, command);
  cli::add_tune(app, command);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "error: " << printable(e.what()) << " (see swarmnav --help)\n";
    return cli::kBadInput;
  }
  // every message may quote user text (paths, names, values): printable() keeps it one line
  try {
    return command ? command(stop) : cli::kOk;
  } catch (const Interrupted&) {
    return stop.report("nothing was written");
  } catch (const InputError& e) {
    std::cerr << "error: " << printable(e.what()) << '\n';
    return cli::kBadInput;
  } catch (const NumericalError& e) {
    std::cerr << "error: " << printable(e.what()) << '\n';
    return cli::kNumericalFailure;
  } catch (const std::exception& e) {
    std::cerr << "internal error: " << printable(e.what()) << '\n';
    return cli::kInternalError;
  }
}
