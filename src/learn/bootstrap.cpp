#include "learn/bootstrap.hpp"

#include <algorithm>
#include <cmath>

#include "core/rng.hpp"

namespace swarmnav {

std::vector<std::optional<Interval>> bootstrap_intervals(std::span<const RunFigure> figures, std::uint64_t seed,
                                                         int replicates, const StopFlag* stop) {
  std::vector<std::optional<Interval>> out(figures.size());
  const std::size_t runs = figures.empty() ? 0 : figures.front().num.size();
  if (runs < 2 || replicates < 1) return out;
  std::vector<std::vector<double>> values(figures.size());
  std::vector<std::uint32_t> drawn(runs);
  Rng rng = stream_rng(seed, 0, stream::bootstrap);
  for (int b = 0; b < replicates; ++b) {
    throw_if_stopped(stop);
    for (std::uint32_t& r : drawn) r = rng.below(static_cast<std::uint32_t>(runs));
    for (std::size_t f = 0; f < figures.size(); ++f) {
      double num = 0.0, den = 0.0;
      for (std::uint32_t r : drawn) num += figures[f].num[r], den += figures[f].den[r];
      if (den != 0.0) values[f].push_back(num / den);
    }
  }
  for (std::size_t f = 0; f < figures.size(); ++f) {
    std::vector<double>& v = values[f];
    if (v.size() * 40 < static_cast<std::size_t>(replicates) * 39) continue;
    std::sort(v.begin(), v.end());
    const auto at = [&](double q) {
      return v[std::min(v.size() - 1, static_cast<std::size_t>(std::floor(q * static_cast<double>(v.size()))))];
    };
    out[f] = Interval{at(0.025), at(0.975)};
  }
  return out;
}

}  // namespace swarmnav
