// FieldError: the first problem found in an input, as the field it concerns and what is wrong
#pragma once

#include <string>
#include <string_view>

namespace swarmnav {

struct FieldError {
  std::string field;    // a path such as "obstacles[3]" or "moving_obstacles[0].region"
  std::string message;  // what is wrong, for a human
};

// text from an input, made safe for a one-line message: control characters become \xNN
inline std::string printable(std::string_view text) {
  static constexpr char hex[] = "0123456789abcdef";
  std::string out;
  for (unsigned char ch : text) {
    if (ch >= 0x20 && ch != 0x7f) {
      out += static_cast<char>(ch);
    } else {
      out += "\\x";
      out += hex[ch >> 4];
      out += hex[ch & 15];
    }
  }
  return out;
}

}  // namespace swarmnav
