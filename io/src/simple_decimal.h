#pragma once
// Clinger's fast path for the decimals scanners write ("-12.3456"): the digits as one integer m and the
// count k of digits after the point give the value m / 10^k, one IEEE division of two exact doubles when
// m <= 2^53 and k <= 22, hence correctly rounded: the double std::from_chars gives (W. D. Clinger, "How to
// read floating point numbers accurately", PLDI 1990; fast_float's first path). Anything else (an exponent,
// more digits, inf, nan) is left to std::from_chars.

#include <cstdint>

namespace spacecurve::io::detail {

/// Parses all of `[a, b)` as `-?digits[.digits]` (at least one digit) into `value`; false, `value`
/// untouched, if the text is not of that form or outside the exact range (the caller then uses from_chars).
inline bool parseSimpleDecimal(const char* a, const char* b, double& value) {
  static constexpr double kPow10[23] = {1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,  1e8,  1e9,  1e10, 1e11,
                                        1e12, 1e13, 1e14, 1e15, 1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};
  const bool negative = a < b && *a == '-';
  if (negative) ++a;
  std::uint64_t m = 0;
  int digits = 0, fraction = 0;
  for (; a < b && static_cast<unsigned>(*a - '0') < 10; ++a, ++digits) m = 10 * m + static_cast<unsigned>(*a - '0');
  if (a < b && *a == '.')
    for (++a; a < b && static_cast<unsigned>(*a - '0') < 10; ++a, ++digits, ++fraction)
      m = 10 * m + static_cast<unsigned>(*a - '0');
  if (a != b || digits == 0 || digits > 19 || fraction > 22 || m > (std::uint64_t{1} << 53)) return false;
  const double v = static_cast<double>(m) / kPow10[fraction];
  value = negative ? -v : v;
  return true;
}

}  // namespace spacecurve::io::detail
