// swarmnav: the command line. Exit status 0 ok, 2 bad input, 3 a numerical failure (a NaN or
// an infinity the guards caught), 1 any other internal failure; 130/143 after SIGINT/SIGTERM.
#include <cstdio>
#include <exception>
#include <iostream>

#include "cli/commands.hpp"
#include "core/numerical_error.hpp"
#include "io/input_error.hpp"

int main(int argc, char** argv) {
  using namespace swarmnav;
  CLI::App app{"swarmnav: swarm and pheromone reinforcement learning for robot path search"};
  app.set_version_flag("--version", std::string("swarmnav ") + SWARMNAV_VERSION);
  app.require_subcommand(1);
  cli::Action action;
  cli::add_run(app, action);
  cli::add_solve(app, action);
  cli::add_check_world(app, action);
  cli::add_validate(app, action);
  cli::add_calibrate(app, action);
  cli::add_export(app, action);
  cli::add_render(app, action);
  cli::add_sweep(app, action);
  cli::add_report(app, action);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "error: " << e.what() << " (see swarmnav --help)\n";
    return cli::kBadInput;
  }
  try {
    return action ? action() : cli::kOk;
  } catch (const InputError& e) {
    std::cerr << "error: " << e.what() << '\n';
    return cli::kBadInput;
  } catch (const NumericalError& e) {
    std::cerr << "error: " << e.what() << '\n';
    return cli::kNumericalFailure;
  } catch (const std::exception& e) {
    std::cerr << "internal error: " << e.what() << '\n';
    return cli::kInternalError;
  }
}
