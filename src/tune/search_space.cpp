#include "tune/search_space.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace swarmnav::tune {

double value_at(const ParamRange& range, double u) {
  u = std::clamp(u, 0.0, 1.0);
  const double value = range.scale == Scale::log ? range.min * std::pow(range.max / range.min, u)
                                                 : range.min + u * (range.max - range.min);
  // pow may land a rounding beyond an end: the range is a promise
  const double inside = std::clamp(value, range.min, range.max);
  return range.integer ? std::round(inside) : inside;
}

double unit_of(const ParamRange& range, double value) {
  if (range.max == range.min) return 0.0;
  const double u = range.scale == Scale::log ? std::log(value / range.min) / std::log(range.max / range.min)
                                             : (value - range.min) / (range.max - range.min);
  return std::clamp(u, 0.0, 1.0);
}

std::vector<double> values_at(std::span<const ParamRange> space, std::span<const double> unit) {
  if (unit.size() != space.size()) throw std::invalid_argument("values_at: a point of another dimension");
  std::vector<double> values(space.size());
  for (std::size_t k = 0; k < space.size(); ++k) values[k] = value_at(space[k], unit[k]);
  return values;
}

}  // namespace swarmnav::tune
