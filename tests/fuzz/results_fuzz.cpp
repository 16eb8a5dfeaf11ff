// the result files read back (render, export, report): the same bytes through the parsers of
// curves.csv, agent_curves.csv, evaluation.csv, pheromone.csv, paths.csv and poses.csv. An
// algorithm's name they accept must pass the file-name rule: it names the figures drawn of it
#include <cstdlib>

#include "core/file_name.hpp"
#include "fuzz_target.hpp"
#include "io/curves_csv.hpp"
#include "io/input_error.hpp"
#include "io/pose_trace_csv.hpp"

namespace {
template <class Items>
void names_are_file_names(const Items& items) {
  for (const auto& item : items)
    if (swarmnav::file_name_problem(item.algorithm)) std::abort();  // a name that would leave --out
}

template <class Parse>
void refused_or_named(Parse parse) {
  try {
    names_are_file_names(parse());
  } catch (const swarmnav::InputError&) {
  }
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace swarmnav;
  const std::string_view text = fuzz::text_of(data, size);
  refused_or_named([&] { return parse_curves_csv(text, "curves.csv"); });
  refused_or_named([&] { return parse_agent_curves_csv(text, "agent_curves.csv"); });
  refused_or_named([&] { return parse_evaluation_csv(text, "evaluation.csv"); });
  refused_or_named([&] { return parse_pheromone_csv(text, "pheromone.csv"); });
  refused_or_named([&] { return parse_paths_csv(text, "paths.csv"); });
  try {
    (void)parse_pose_trace(text, "poses.csv");
  } catch (const InputError&) {
  }
  return 0;
}
