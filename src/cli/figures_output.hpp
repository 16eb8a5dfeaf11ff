// writing figures: every PNG of a command into one directory, atomically, and the one line
// that names them (shared by render, run --render and validate --render)
#pragma once

#include <string>
#include <vector>

#include "experiment/figures.hpp"
#include "io/output_dir.hpp"

namespace swarmnav::cli {

// writes every figure into the claimed folder at once, then keeps it
void write_figures(OutputDir& dir, const std::vector<Figure>& figures);
// a pose trace drawn on a world: its validation.json beside it (when there is one) names the
// world, and its poses lie in the world's arena (InputError naming the trace)
void refuse_trace_of_another_world(const WorldDef& world, const PoseTrace& trace, const std::string& file);

void print_figures(const std::string& dir, const std::vector<Figure>& figures);

}  // namespace swarmnav::cli
