// the space a tuner searches (docs/tuning.md "The optimisers"): named parameters, each over a
// range, on a linear or a logarithmic scale, integers rounded. Optimisers work in the unit cube
// [0, 1]^d; a point of it maps onto the ranges here, so that every optimiser sees parameters of
// any magnitude alike
#pragma once

#include <span>
#include <string>
#include <vector>

namespace swarmnav::tune {

enum class Scale { linear, log };

struct ParamRange {
  std::string name;
  double min = 0.0, max = 1.0;  // min <= max; log: min > 0
  Scale scale = Scale::linear;
  bool integer = false;  // the value rounded to the nearest integer
};

// the value of a unit coordinate u in [0, 1] (clamped): min + u (max - min), or on the log
// scale min (max / min)^u; rounded for an integer parameter
double value_at(const ParamRange& range, double u);

// the unit coordinate of a value (the inverse of value_at before rounding, clamped to [0, 1])
double unit_of(const ParamRange& range, double value);

// every coordinate of a unit point mapped onto its range
std::vector<double> values_at(std::span<const ParamRange> space, std::span<const double> unit);

}  // namespace swarmnav::tune
