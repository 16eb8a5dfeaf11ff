// InputError: bad input, reported as one line naming the file (or flag) and the field
#pragma once

#include <stdexcept>
#include <string>

#include "core/field_error.hpp"

namespace swarmnav {

class InputError : public std::runtime_error {
 public:
  // source: a file path or a flag such as "--set"; field may be empty (a syntax error)
  InputError(const std::string& source, const std::string& field, const std::string& message)
      : std::runtime_error(source + ": " + (field.empty() ? "" : field + ": ") + message) {}
  InputError(const std::string& source, const FieldError& e) : InputError(source, e.field, e.message) {}
};

}  // namespace swarmnav
