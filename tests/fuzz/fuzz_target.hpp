// the libFuzzer entry point every target defines; a target accepts any bytes and either
// parses them or refuses them with InputError: any other exception, a crash or a sanitizer
// report is a finding
#pragma once

#include <cstddef>
#include <cstdint>
#include <string_view>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

namespace swarmnav::fuzz {

inline std::string_view text_of(const std::uint8_t* data, std::size_t size) {
  return {reinterpret_cast<const char*>(data), size};
}

}  // namespace swarmnav::fuzz
