// writing figures: every PNG of a command into one directory, atomically, and the one line
// that names them (shared by render, run --render and validate --render)
#pragma once

#include <string>
#include <vector>

#include "experiment/figures.hpp"

namespace swarmnav::cli {

// refuses a `dir` that is a file or unwritable (InputError naming `flag`); then writes all
void write_figures(const std::string& dir, const std::string& flag, const std::vector<Figure>& figures);
void print_figures(const std::string& dir, const std::vector<Figure>& figures);

}  // namespace swarmnav::cli
