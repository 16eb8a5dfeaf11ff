// --simd, of `run` and `sweep`: the instruction set the SIMD lanes run on, or off (one run at a
// time); the results are the same bytes every way (docs/algorithms.md "Eight runs in SIMD lanes")
#pragma once

#include <CLI/CLI.hpp>

#include <string>

#include "experiment/experiment.hpp"

namespace swarmnav::cli {

void add_simd_option(CLI::App* cmd, std::string& simd);
// InputError naming --simd for a name that is none of them
LaneOptions lane_options(const std::string& simd);

}  // namespace swarmnav::cli
