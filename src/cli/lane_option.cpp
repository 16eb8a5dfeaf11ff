#include "cli/lane_option.hpp"

#include "io/input_error.hpp"

namespace swarmnav::cli {

void add_simd_option(CLI::App* cmd, std::string& simd) {
  cmd->add_option("--simd", simd,
                  "the SIMD lanes' instruction set: best (default), avx512, avx2, sse4, portable, or off (one run at "
                  "a time); the same results every way");
}

LaneOptions lane_options(const std::string& simd) {
  if (simd.empty()) return {};
  if (simd == "off") return {false, SimdTarget::best};
  if (const auto target = parse_simd_target(simd)) return {true, *target};
  throw InputError("--simd", "", "must be best, avx512, avx2, sse4, portable or off (got " + simd + ")");
}

}  // namespace swarmnav::cli
