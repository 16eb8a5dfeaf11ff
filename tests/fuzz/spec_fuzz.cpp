// the experiment spec (a run's --spec), the sweep spec and the claims file: the same bytes
// go through all three parsers, with the shipped worlds reachable from the sweep's folder
#include "fuzz_target.hpp"
#include "io/claims_json.hpp"
#include "io/input_error.hpp"
#include "io/spec_json.hpp"
#include "io/sweep_json.hpp"

#ifndef SWARMNAV_EXPERIMENTS_DIR
#error "SWARMNAV_EXPERIMENTS_DIR: the folder sweep specs resolve their worlds against"
#endif

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace swarmnav;
  const std::string_view text = fuzz::text_of(data, size);
  try {
    ParamSet set;
    set.apply_spec(text, "fuzz.json");
    set.check();
  } catch (const InputError&) {
  }
  try {
    (void)parse_sweep(text, "fuzz.json", SWARMNAV_EXPERIMENTS_DIR);
  } catch (const InputError&) {
  }
  try {
    (void)parse_claims(text, "fuzz.json");
  } catch (const InputError&) {
  }
  return 0;
}
