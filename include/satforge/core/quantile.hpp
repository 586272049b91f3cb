#pragma once
/// @file quantile.hpp  The sample quantile of a set of values, linear between order statistics
/// (Hyndman & Fan 1996 definition 7, numpy's default "linear").
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

namespace satforge {

/// The `q` quantile (0..1) of `values` (taken by value: sorted here). Throws std::invalid_argument
/// for no values or q outside [0, 1].
inline double quantile(std::vector<double> values, double q) {
  if (values.empty() || !(q >= 0.0 && q <= 1.0)) throw std::invalid_argument("quantile: no values or q outside [0, 1]");
  std::sort(values.begin(), values.end());
  const double position = q * static_cast<double>(values.size() - 1);
  const std::size_t i = static_cast<std::size_t>(std::floor(position));
  const std::size_t i1 = std::min(i + 1, values.size() - 1);
  return values[i] + (position - static_cast<double>(i)) * (values[i1] - values[i]);
}

}  // namespace satforge
