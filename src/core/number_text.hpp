#pragma once
/// @file number_text.hpp  (internal to src/) Numbers and vectors as short text for error messages
/// and report notes, with a chosen number of significant digits (printf %.*g).
#include <cmath>
#include <cstdio>
#include <string>

#include "satforge/core/types.hpp"

namespace satforge::text_detail {

/// `x` with `Digits` significant digits (printf %.*g), e.g. significant_digits<4>(1.3778e-5) is
/// "1.378e-05", significant_digits<6>(400.0) is "400"; "nan" and "inf" as printf gives them.
template <int Digits>
std::string significant_digits(double x) {
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.*g", Digits, x);
  return buf;
}

/// `x` with up to 15 significant digits (so 120.00000000000001 reads "120"): plain digits from
/// 1e-5 to 1e12 ("0.1", "6878.137", "31557600"), an exponent outside ("3.986004415e+14").
inline std::string number_text(double x) {
  char buf[48];
  const double a = std::abs(x);
  if (x != 0.0 && std::isfinite(x) && (a >= 1e12 || a < 1e-5)) {
    std::snprintf(buf, sizeof buf, "%.14e", x);
    std::string s = buf;
    const std::size_t e = s.find('e');
    std::string mantissa = s.substr(0, e);
    mantissa.erase(mantissa.find_last_not_of('0') + 1);
    if (mantissa.back() == '.') mantissa.pop_back();
    return mantissa + s.substr(e);
  }
  std::snprintf(buf, sizeof buf, "%.15g", x);
  return buf;
}

/// "(x, y, z)" with 17 significant digits each (round-trips a double).
inline std::string vec_text(const vec3& v) {
  return "(" + significant_digits<17>(v.x()) + ", " + significant_digits<17>(v.y()) + ", " +
         significant_digits<17>(v.z()) + ")";
}

}  // namespace satforge::text_detail
