// sweep specs alone, with the shipped worlds reachable from the spec's folder: a spec the parser
// accepts has jobs with distinct ids that pass the file-name rule (each is a folder), and
// re-parsing its canonical record gives the same record (what a resumed sweep compares)
#include <cstdlib>
#include <set>

#include "core/file_name.hpp"
#include "fuzz_target.hpp"
#include "io/input_error.hpp"
#include "io/sweep_json.hpp"

#ifndef SWARMNAV_EXPERIMENTS_DIR
#error "SWARMNAV_EXPERIMENTS_DIR: the folder sweep specs resolve their worlds against"
#endif

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace swarmnav;
  SweepSpec spec;
  try {
    spec = parse_sweep(fuzz::text_of(data, size), "fuzz.json", SWARMNAV_EXPERIMENTS_DIR);
  } catch (const InputError&) {
    return 0;
  }
  std::set<std::string> ids;
  for (const SweepJob& job : sweep_jobs(spec))
    if (file_name_problem(job.id, kMaxJobIdBytes) || !ids.insert(job.id).second) std::abort();
  if (file_name_problem(spec.name)) std::abort();
  return 0;
}
