// Reference values for the formula tests: a function evaluated by MPFR in
// 128 bits (correctly rounded there), compared with a double in units of the
// last place of the exact value.
#pragma once

#include <mpfr.h>

#include <cmath>
#include <string>

namespace yieldtrack::reference {

using MpfrUnary = int (*)(mpfr_ptr, mpfr_srcptr, mpfr_rnd_t);

// f(x) in 128 bits, as a long double (64 bits: enough to measure a double's ulps).
inline long double exact(MpfrUnary f, double x) {
  mpfr_t a, r;
  mpfr_init2(a, 128);
  mpfr_init2(r, 128);
  mpfr_set_d(a, x, MPFR_RNDN);
  f(r, a, MPFR_RNDN);
  const long double v = mpfr_get_ld(r, MPFR_RNDN);
  mpfr_clear(a);
  mpfr_clear(r);
  return v;
}

// The decimal `text` in 128 bits.
inline long double decimal(const std::string& text) {
  mpfr_t r;
  mpfr_init2(r, 128);
  mpfr_set_str(r, text.c_str(), 10, MPFR_RNDN);
  const long double v = mpfr_get_ld(r, MPFR_RNDN);
  mpfr_clear(r);
  return v;
}

// |computed - exact| in ulps of the double nearest the exact value.
inline double ulps(double computed, long double exact_value) {
  if (std::isinf(exact_value) || std::isinf(computed))
    return computed == static_cast<double>(exact_value) ? 0 : INFINITY;
  const double nearest = static_cast<double>(exact_value);
  const double ulp = std::nextafter(std::abs(nearest), INFINITY) - std::abs(nearest);
  return static_cast<double>(std::abs(static_cast<long double>(computed) - exact_value) / ulp);
}

}  // namespace yieldtrack::reference
