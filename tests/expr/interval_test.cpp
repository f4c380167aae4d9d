// Interval arithmetic: the enclosures contain the true values (computed in long double, and in
// 50 digits when long double is too close to a bound to decide), point arguments give narrow
// results, exact results stay exact, extrema and poles are found, undefined propagates.
// Mutations: deliberately broken variants of the interval evaluation, each of
// which must make this program (test_expr) fail. scripts/mutate-expr applies
// each line in turn to the sources (the text left of " => " replaced by the
// text right of it, exactly once), rebuilds test_expr, runs it and restores
// the file; it reports a mutation that no test notices.
// clang-format off
// mutation expr/interval.cpp: directed(f, x, MPFR_RNDU); } => directed(f, x, MPFR_RNDN); }
// mutation expr/interval.cpp: directed(f, x, MPFR_RNDD); } => directed(f, x, MPFR_RNDN); }
// mutation expr/interval.cpp: return r.error <= 0 ? r.value : std::nextafter(r.value, kInf); => return r.value;
// mutation expr/interval.cpp: mpfr_ceil(first, first); => mpfr_floor(first, first);
// mutation expr/interval.cpp: return mpfr_lessequal_p(first, last) != 0; => return false;
// mutation expr/interval.cpp: mpfr_sub_d(first, first, phase, MPFR_RNDD); => mpfr_add_d(first, first, phase, MPFR_RNDD);
// mutation expr/interval.cpp: periodic(mpfr_sin, x, 0.5, 1.5) => periodic(mpfr_sin, x, 0.5, 0.5)
// mutation expr/interval.cpp: may_contain(x, 0.5, 1) ? Interval::entire() => may_contain(x, 0.5, 2) ? Interval::entire()
// mutation expr/interval.cpp: increasing(mpfr_cosh, abs(x)) => increasing(mpfr_cosh, x)
// mutation expr/interval.cpp: const Interval base = n % 2 == 0 ? abs(x) : x; => const Interval base = x;
// mutation expr/interval.cpp: x.lo > -1 && x.hi < 1 ? increasing(mpfr_atanh, x) => x.lo >= -1 && x.hi <= 1 ? increasing(mpfr_atanh, x)
// mutation expr/interval.cpp: return {p, std::fma(a, b, -p)}; => return {p, 0};
// mutation expr/interval_evaluation.cpp: v[i] = n.enclosure; => v[i] = Interval::point(n.value);
// mutation expr/interval_evaluation.cpp: const Interval h = hull(then_value, else_value); => const Interval h = then_value;
// mutation expr/parser.cpp: mpfr_strtofr(value, text.c_str(), nullptr, 10, MPFR_RNDU); => mpfr_strtofr(value, text.c_str(), nullptr, 10, MPFR_RNDN);
// mutation expr/parser.cpp: mpfr_const_pi(pi, MPFR_RNDU); => mpfr_const_pi(pi, MPFR_RNDN);
// mutation expr/derivative.cpp: return d.negate(d.times(d.node(Operation::kSin, a), da)); => return d.times(d.node(Operation::kSin, a), da);
// mutation expr/derivative.cpp: return d.times(d.node(Operation::kSign, a), da); => return da;
// mutation expr/breakpoints.cpp: return a.hi < b.lo || b.hi < a.lo; => return true;
// mutation expr/breakpoints.cpp: b.jump = gap.lo > change.hi || -gap.hi > change.hi; => b.jump = !(gap.lo > change.hi || -gap.hi > change.hi);
// clang-format on
#include <gtest/gtest.h>

#include <algorithm>
#include <boost/math/constants/constants.hpp>
#include <boost/multiprecision/cpp_bin_float.hpp>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include <yieldtrack/expr/interval.h>

namespace yieldtrack {
namespace {

namespace mp = boost::multiprecision;
using Big = mp::number<mp::cpp_bin_float<50>, mp::et_off>;

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kHalfPi = 1.5707963267948966;

struct Range {
  double lo, hi;
};

class Sampler {
 public:
  explicit Sampler(std::uint64_t seed) : rng_(seed) {}

  double uniform(double a, double b) {
    return a < b ? std::uniform_real_distribution<double>(a, b)(rng_) : a;
  }
  int below(int n) { return std::uniform_int_distribution<int>(0, n - 1)(rng_); }

  // A value in r: uniform, of a random order of magnitude, next to an end, or next to 0.
  double value(Range r) {
    const double top = std::max(std::abs(r.lo), std::abs(r.hi));
    const double sign = below(2) ? 1 : -1;
    double v = uniform(r.lo, r.hi);
    switch (below(4)) {
      case 1:
        v = sign * top * std::pow(10.0, -uniform(0, 40));
        break;
      case 2: {
        const double end = below(2) ? r.lo : r.hi;
        v = end -
            (end == r.lo ? -1 : 1) * std::max(std::abs(end), 1.0) * std::pow(10.0, -uniform(1, 17));
        break;
      }
      case 3:
        v = sign * std::pow(10.0, -uniform(0, 300));
        break;
    }
    return v >= r.lo && v <= r.hi ? v : uniform(r.lo, r.hi);
  }

  // An interval inside r: a point, a few ulps, a relative width, two values, or touching 0.
  Interval interval(Range r) {
    const double a = value(r);
    double b = a;
    switch (below(5)) {
      case 1:
        for (int k = below(4); k >= 0; --k) b = std::nextafter(b, kInf);
        break;
      case 2:
        b = a + std::max(std::abs(a), 1e-300) * std::pow(10.0, -uniform(0, 16));
        break;
      case 3:
        b = value(r);
        break;
      case 4:
        b = r.lo <= 0 && 0 <= r.hi ? 0 : value(r);
        break;
    }
    b = std::clamp(b, r.lo, r.hi);
    return {std::min(a, b), std::max(a, b)};
  }

  // The ends and two random points of x.
  std::vector<double> points(const Interval& x) {
    return {x.lo, x.hi, uniform(x.lo, x.hi),
            below(2) ? std::nextafter(x.lo, x.hi) : std::nextafter(x.hi, x.lo)};
  }

 private:
  std::mt19937_64 rng_;
};

// A reference function, in long double and in 50 digits, from one generic lambda.
template <class... Args>
struct Reference {
  long double (*low)(Args...);
  Big (*high)(Args...);
};

template <class F>
Reference<long double> unary_reference(F) {
  return {[](long double v) { return static_cast<long double>(F{}(v)); },
          [](long double v) { return Big(F{}(Big(v))); }};
}

template <class F>
Reference<long double, long double> binary_reference(F) {
  return {[](long double a, long double b) { return static_cast<long double>(F{}(a, b)); },
          [](long double a, long double b) { return Big(F{}(Big(a), Big(b))); }};
}

// The checks done and failed, with the first failure.
struct Tally {
  int checked = 0, failed = 0;
  std::string first;
  void fail(const std::string& what) {
    if (failed++ == 0) first = what;
  }
};

std::string show(const Interval& r) {
  char text[120];
  std::snprintf(text, sizeof text, "[%.17g, %.17g]%s", r.lo, r.hi, r.defined ? "" : " undefined");
  return text;
}

// Whether r contains the reference value at args; decided in long double when it is clearly
// (1e-17 relative) inside, else in 50 digits. Arguments outside the domain (a value that is NaN
// or infinite) are skipped. describe() names the case, for a failure.
template <class... Args, class Describe, class... Numbers>
void check(const Interval& r, const Reference<Args...>& ref, Tally& tally, Describe describe,
           Numbers... args) {
  const long double v = ref.low(static_cast<long double>(args)...);
  if (!std::isfinite(v)) return;
  ++tally.checked;
  const long double margin = 1e-17L * std::abs(v);
  if (r.lo < v - margin && v + margin < r.hi) return;
  const Big exact = ref.high(static_cast<long double>(args)...);
  if (Big(r.lo) <= exact && exact <= Big(r.hi)) return;
  tally.fail(describe() + " = " + exact.str(20) + " not in " + show(r));
}

std::string arguments(double x) {
  char text[40];
  std::snprintf(text, sizeof text, "(%.17g)", x);
  return text;
}

std::string arguments(double x, double y) {
  char text[80];
  std::snprintf(text, sizeof text, "(%.17g, %.17g)", x, y);
  return text;
}

void expect_passed(const Tally& tally, const std::string& name, int min_checked) {
  EXPECT_EQ(tally.failed, 0) << name << ": " << tally.failed << " of " << tally.checked
                             << " failed, first: " << tally.first;
  EXPECT_GE(tally.checked, min_checked) << name;
}

double step(double v, int ulps) {
  for (int i = 0; i < ulps; ++i) v = std::nextafter(v, kInf);
  return v;
}

constexpr int kWidened = 1;  // MPFR rounds down and up: a point argument gives at most 1 ulp

struct UnaryCase {
  const char* name;
  Interval (*f)(const Interval&);
  Reference<long double> ref;
  std::vector<Range> domains;  // where random intervals are drawn
  Range points;                // where a point argument gives a defined result...
  int ulps;                    // ...at most this many ulps wide
};

std::vector<UnaryCase> unary_cases() {
  using std::abs, std::acos, std::acosh, std::asin, std::asinh, std::atan, std::atanh, std::cos,
      std::cosh, std::exp, std::floor, std::log, std::log10, std::log2, std::sin, std::sinh,
      std::sqrt, std::tan, std::tanh;
  const Range wide{-1e300, 1e300}, positive{1e-300, 1e300};
  return {
      {"sqrt",
       yieldtrack::sqrt,
       unary_reference([](auto v) { return sqrt(v); }),
       {{0, 4}, {0, 1e300}, {0, 1e-300}, {-1, 1}},
       {1e-250, 1e300},
       1},
      {"exp",
       yieldtrack::exp,
       unary_reference([](auto v) { return exp(v); }),
       {{-1, 1}, {-750, 720}, {-40, 40}},
       {-700, 700},
       kWidened},
      {"log",
       yieldtrack::log,
       unary_reference([](auto v) { return log(v); }),
       {{0.5, 2}, positive, {-1, 1}},
       positive,
       kWidened},
      {"log2",
       yieldtrack::log2,
       unary_reference([](auto v) { return log2(v); }),
       {{0.5, 2}, positive},
       positive,
       kWidened},
      {"log10",
       yieldtrack::log10,
       unary_reference([](auto v) { return log10(v); }),
       {{0.5, 2}, positive},
       positive,
       kWidened},
      {"sin",
       yieldtrack::sin,
       unary_reference([](auto v) { return sin(v); }),
       {{-10, 10}, {1.5, 1.65}, {-1.65, -1.5}, {3.1, 3.2}, {-1e6, 1e6}, {1e6 - 10, 1e6 + 10}},
       {-1e6, 1e6},
       kWidened},
      {"cos",
       yieldtrack::cos,
       unary_reference([](auto v) { return cos(v); }),
       {{-10, 10}, {-0.1, 0.1}, {3.1, 3.2}, {6.2, 6.35}, {-1e6, 1e6}, {1e6 - 10, 1e6 + 10}},
       {-1e6, 1e6},
       kWidened},
      {"tan",
       yieldtrack::tan,
       unary_reference([](auto v) { return tan(v); }),
       {{-1.5, 1.5}, {1.5, 1.65}, {-1.65, -1.5}, {-10, 10}, {-1e6, 1e6}},
       {-1.5, 1.5},
       kWidened},
      {"asin",
       yieldtrack::asin,
       unary_reference([](auto v) { return asin(v); }),
       {{-1, 1}, {-2, 2}},
       {-1, 1},
       kWidened},
      {"acos",
       yieldtrack::acos,
       unary_reference([](auto v) { return acos(v); }),
       {{-1, 1}, {-2, 2}},
       {-1, 1},
       kWidened},
      {"atan",
       yieldtrack::atan,
       unary_reference([](auto v) { return atan(v); }),
       {{-10, 10}, wide},
       wide,
       kWidened},
      {"sinh",
       yieldtrack::sinh,
       unary_reference([](auto v) { return sinh(v); }),
       {{-1, 1}, {-720, 720}, {-40, 40}},
       {-700, 700},
       kWidened},
      {"cosh",
       yieldtrack::cosh,
       unary_reference([](auto v) { return cosh(v); }),
       {{-1, 1}, {-720, 720}, {-40, 40}},
       {-700, 700},
       kWidened},
      {"tanh",
       yieldtrack::tanh,
       unary_reference([](auto v) { return tanh(v); }),
       {{-1, 1}, {-40, 40}, wide},
       wide,
       kWidened},
      {"asinh",
       yieldtrack::asinh,
       unary_reference([](auto v) { return asinh(v); }),
       {{-10, 10}, wide},
       wide,
       kWidened},
      {"acosh",
       yieldtrack::acosh,
       unary_reference([](auto v) { return acosh(v); }),
       {{1, 2}, {1, 1e300}, {0, 2}},
       {1, 1e300},
       kWidened},
      {"atanh",
       yieldtrack::atanh,
       unary_reference([](auto v) { return atanh(v); }),
       {{-0.999999, 0.999999}, {-1, 1}, {-0.01, 0.01}},
       {-0.999999, 0.999999},
       kWidened},
      {"abs",
       yieldtrack::abs,
       unary_reference([](auto v) { return abs(v); }),
       {{-10, 10}, wide},
       wide,
       0},
      {"sign",
       yieldtrack::sign,
       unary_reference([](auto v) { return decltype(v)((v > 0) - (v < 0)); }),
       {{-10, 10}, wide},
       wide,
       0},
      {"rint",
       yieldtrack::rint,
       unary_reference([](auto v) { return floor(v + decltype(v)(0.5)); }),
       {{-10, 10}, {-1e20, 1e20}},
       {-1e20, 1e20},
       1},
  };
}

TEST(Interval, UnaryFunctionsEncloseTheTrueValue) {
  Sampler sampler(20240611);
  for (const UnaryCase& c : unary_cases()) {
    Tally tally;
    for (const Range& domain : c.domains) {
      for (int i = 0; i < 2000; ++i) {
        const Interval x = sampler.interval(domain);
        const Interval r = c.f(x);
        for (const double v : sampler.points(x)) {
          const auto describe = [&] { return c.name + arguments(v) + " on " + show(x); };
          check(r, c.ref, tally, describe, v);
        }
      }
    }
    expect_passed(tally, c.name, 2000 * static_cast<int>(c.domains.size()));
  }
}

TEST(Interval, UnaryPointArgumentsGiveNarrowResults) {
  Sampler sampler(7);
  for (const UnaryCase& c : unary_cases()) {
    for (int i = 0; i < 500; ++i) {
      const double v = sampler.value(c.points);
      const Interval r = c.f(Interval::point(v));
      ASSERT_TRUE(r.bounded()) << c.name << arguments(v) << " = " << show(r);
      ASSERT_LE(r.hi, step(r.lo, c.ulps)) << c.name << arguments(v) << " = " << show(r);
    }
  }
}

struct BinaryCase {
  const char* name;
  Interval (*f)(const Interval&, const Interval&);
  Reference<long double, long double> ref;
  std::vector<std::pair<Range, Range>> domains;  // where random intervals are drawn
  std::pair<Range, Range> points;  // where point arguments give a result (if normal)...
  int ulps;                        // ...at most this many ulps wide
};

Interval add(const Interval& x, const Interval& y) { return x + y; }
Interval subtract(const Interval& x, const Interval& y) { return x - y; }
Interval multiply(const Interval& x, const Interval& y) { return x * y; }
Interval divide(const Interval& x, const Interval& y) { return x / y; }

// pow's sign rule for integer exponents of negative bases (other exponents of them give NaN
// in std::pow; the interval is then entire(), which the tests need not tell apart).
struct Power {
  template <class T>
  T operator()(T x, T y) const {
    using std::abs, std::fmod, std::pow;
    const T m = pow(abs(x), y);
    return x < 0 && fmod(y, T(2)) != 0 ? T(-m) : m;
  }
};

std::vector<BinaryCase> binary_cases() {
  using std::atan2;
  const Range small{-10, 10}, wide{-1e300, 1e300}, tiny{-1e-300, 1e-300}, moderate{-1e100, 1e100};
  const std::vector<std::pair<Range, Range>> arithmetic{
      {small, small}, {wide, wide}, {tiny, tiny}, {wide, tiny}, {{1, 2}, {-3, 3}}};
  return {
      {"+",
       add,
       binary_reference([](auto a, auto b) { return a + b; }),
       arithmetic,
       {moderate, moderate},
       1},
      {"-",
       subtract,
       binary_reference([](auto a, auto b) { return a - b; }),
       arithmetic,
       {moderate, moderate},
       1},
      {"*",
       multiply,
       binary_reference([](auto a, auto b) { return a * b; }),
       arithmetic,
       {moderate, moderate},
       1},
      {"/",
       divide,
       binary_reference([](auto a, auto b) { return a / b; }),
       arithmetic,
       {moderate, moderate},
       1},
      // x^-n = 1 / x^n keeps the relative width of x^n, which can be twice as many ulps in the
      // binade of 1 / x^n, and rounds once more on each side.
      {"pow",
       yieldtrack::pow,
       binary_reference(Power{}),
       {{{0, 10}, {-5, 5}}, {{1e-3, 1e3}, {-50, 50}}, {{0.5, 2}, {0, 1}}, {{0, 1}, {0.01, 3}}},
       {{1e-3, 1e3}, {-50, 50}},
       2 * kWidened + 2},
      {"min",
       yieldtrack::min,
       binary_reference([](auto a, auto b) { return a < b ? a : b; }),
       {{small, small}},
       {small, small},
       0},
      {"max",
       yieldtrack::max,
       binary_reference([](auto a, auto b) { return a < b ? b : a; }),
       {{small, small}},
       {small, small},
       0},
      {"atan2",
       yieldtrack::atan2,
       binary_reference([](auto y, auto x) { return atan2(y, x); }),
       {{small, small}, {small, {1e-3, 1e3}}, {{0, 10}, {1e-3, 1e3}}},
       {small, small},
       kWidened},
  };
}

TEST(Interval, BinaryOperationsEncloseTheTrueValue) {
  Sampler sampler(99);
  for (const BinaryCase& c : binary_cases()) {
    Tally tally;
    for (const auto& [xs, ys] : c.domains) {
      for (int i = 0; i < 2000; ++i) {
        const Interval x = sampler.interval(xs), y = sampler.interval(ys);
        const Interval r = c.f(x, y);
        for (const double a : sampler.points(x)) {
          for (const double b : sampler.points(y)) {
            const auto describe = [&] {
              return c.name + arguments(a, b) + " on " + show(x) + " and " + show(y);
            };
            check(r, c.ref, tally, describe, a, b);
          }
        }
      }
    }
    expect_passed(tally, c.name, 4000 * static_cast<int>(c.domains.size()));
  }
}

TEST(Interval, IntegerPowersEncloseTheTrueValueForEverySign) {
  const auto ref = binary_reference(Power{});
  Sampler sampler(3);
  Tally tally;
  for (const int n : {-7, -3, -2, -1, 0, 1, 2, 3, 4, 5, 8, 9, 16, 31, 100}) {
    for (const Range& domain : std::vector<Range>{{-3, 3}, {-1.5, 0.5}, {-1e3, 1e3}}) {
      for (int i = 0; i < 300; ++i) {
        const Interval x = sampler.interval(domain);
        const Interval r = pow(x, Interval::point(n));
        for (const double v : sampler.points(x)) {
          const auto describe = [&] { return "pow" + arguments(v, n) + " on " + show(x); };
          check(r, ref, tally, describe, v, n);
        }
      }
    }
  }
  expect_passed(tally, "integer pow", 40000);
}

TEST(Interval, BinaryPointArgumentsGiveNarrowResults) {
  Sampler sampler(11);
  for (const BinaryCase& c : binary_cases()) {
    for (int i = 0; i < 500; ++i) {
      const double x = sampler.value(c.points.first), y = sampler.value(c.points.second);
      const double plain = c.ref.low(x, y);
      if (!(std::isnormal(plain) && std::abs(plain) < 1e300 && std::abs(plain) > 1e-290)) continue;
      const Interval r = c.f(Interval::point(x), Interval::point(y));
      ASSERT_TRUE(r.bounded()) << c.name << arguments(x, y) << " = " << show(r);
      ASSERT_LE(r.hi, step(r.lo, c.ulps)) << c.name << arguments(x, y) << " = " << show(r);
    }
  }
}

void expect_exactly(const Interval& r, double lo, double hi) {
  EXPECT_EQ(r.lo, lo) << show(r);
  EXPECT_EQ(r.hi, hi) << show(r);
  EXPECT_TRUE(r.defined) << show(r);
}

TEST(Interval, ExactResultsStayExact) {
  expect_exactly(Interval::point(0) * Interval{1, 2}, 0, 0);
  expect_exactly(Interval{2, 3} * Interval{4, 5}, 8, 15);
  expect_exactly(Interval{-2, 3} * Interval{4, 5}, -10, 15);
  expect_exactly(Interval{1, 3} / Interval{4, 8}, 0.125, 0.75);
  expect_exactly(Interval{0.5, 1} - Interval{0.25, 0.5}, 0, 0.75);
  expect_exactly(sqrt(Interval{4, 9}), 2, 3);
  expect_exactly(sqrt(Interval{0, 4}), 0, 2);
  expect_exactly(pow(Interval{-2, 3}, Interval::point(2)), 0, 9);
  expect_exactly(pow(Interval{0.5, 1.5} - Interval::point(1), Interval::point(2)), 0, 0.25);
  expect_exactly(pow(Interval{-2, 3}, Interval::point(3)), -8, 27);
  expect_exactly(pow(Interval{-2, -1}, Interval::point(-1)), -1, -0.5);
  expect_exactly(pow(Interval{-5, 7}, Interval::point(0)), 1, 1);
  expect_exactly(pow(Interval{0, 1}, Interval{0.5, 2}), 0, 1);
  expect_exactly(abs(Interval{-2, 1}), 0, 2);
  expect_exactly(sign(Interval{-3, 0}), -1, 0);
  expect_exactly(rint(Interval{0.4, 2.5}), 0, 3);
  // floor(x + 0.5) is 0, but 1 when x + 0.5 is rounded: both are in.
  expect_exactly(rint(Interval::point(0.49999999999999994)), 0, 1);
  expect_exactly(min(Interval{0, 5}, Interval{1, 2}), 0, 2);
  expect_exactly(max(Interval{0, 5}, Interval{1, 2}), 1, 5);
  EXPECT_EQ(exp(Interval{-kInf, 0}).lo, 0);
  EXPECT_EQ(exp(Interval{-kInf, 0}).hi, 1);
}

TEST(Interval, KnownFunctionValuesAreNotWidened) {
  EXPECT_EQ(log(Interval{1, 2}).lo, 0);
  EXPECT_EQ(log10(Interval{0.5, 1}).hi, 0);
  EXPECT_EQ(sin(Interval{0, 1}).lo, 0);
  EXPECT_EQ(sinh(Interval{-1, 0}).hi, 0);
  EXPECT_EQ(exp(Interval{0, 1}).lo, 1);
  EXPECT_EQ(cosh(Interval{-1, 2}).lo, 1);
  EXPECT_EQ(acosh(Interval{1, 2}).lo, 0);
  EXPECT_EQ(acos(Interval{0, 1}).lo, 0);
  EXPECT_EQ(atan2(Interval{0, 1}, Interval{1, 2}).lo, 0);
  EXPECT_EQ(tanh(Interval{-kInf, kInf}).hi, 1);
}

TEST(Interval, RoundingErrorsBelowTheUnderflowThresholdKeepTheirSign) {
  // a^2 = 2^-1000 (1 + 2^-51 + 2^-104): rounded to c = 2^-1000 (1 + 2^-51), the error 2^-1104 is
  // below the smallest subnormal, and so are the residuals of c / a and sqrt(c).
  const double a = 0x1.0000000000001p-500, c = 0x1.0000000000002p-1000;
  const auto expect_strictly_inside = [](const Interval& r, const Big& exact) {
    EXPECT_LT(Big(r.lo), exact) << show(r);
    EXPECT_LT(exact, Big(r.hi)) << show(r);
  };
  expect_strictly_inside(Interval::point(a) * Interval::point(a), Big(a) * Big(a));
  expect_strictly_inside(Interval::point(c) / Interval::point(a), Big(c) / Big(a));
  expect_strictly_inside(sqrt(Interval::point(c)), sqrt(Big(c)));
  // Results that underflow to 0 keep the sign of the exact value in the bounds.
  const Interval tiny = Interval::point(1e-200) * Interval::point(1e-200);
  EXPECT_EQ(tiny.lo, 0);
  EXPECT_GT(tiny.hi, 0);
  EXPECT_EQ((Interval::point(-1e-200) * Interval::point(1e-200)).hi, 0);
  EXPECT_EQ((Interval::point(1e-300) / Interval::point(1e300)).lo, 0);
  EXPECT_EQ(pow(Interval{1e-200, 1}, Interval::point(2)).lo, 0);
  EXPECT_EQ(pow(Interval{-1, -1e-200}, Interval::point(3)).hi, 0);
}

TEST(Interval, TenthPlusFifthIsOneUlpAroundTheExactSum) {
  const Interval s = Interval::point(0.1) + Interval::point(0.2);
  EXPECT_EQ(s.hi, std::nextafter(s.lo, kInf));
  const Big exact = Big(0.1) + Big(0.2);  // both doubles and their sum are exact here
  EXPECT_LT(Big(s.lo), exact);
  EXPECT_LT(exact, Big(s.hi));
}

TEST(Interval, InfinitiesAndOverflowStayOnTheirSide) {
  const Interval big = Interval::point(1e308);
  const Interval overflow = big * Interval::point(10);
  EXPECT_EQ(overflow.lo, std::numeric_limits<double>::max());
  EXPECT_EQ(overflow.hi, kInf);
  EXPECT_EQ((big + big).lo, std::numeric_limits<double>::max());
  EXPECT_EQ((-big - big).hi, -std::numeric_limits<double>::max());
  expect_exactly(Interval{-kInf, 0} + Interval{1, 1}, -kInf, 1);
  expect_exactly(Interval{1, 2} * Interval{3, kInf}, 3, kInf);
  EXPECT_EQ(exp(Interval{0, 1000}).hi, kInf);
  EXPECT_FALSE((Interval::point(0) * Interval{1, kInf}).defined);  // 0 * inf
  EXPECT_FALSE((Interval::point(kInf) - Interval::point(kInf)).defined);
  EXPECT_FALSE((Interval{1, kInf} / Interval{1, kInf}).defined);  // inf / inf
}

TEST(Interval, SinAndCosFindTheirExtrema) {
  EXPECT_EQ(sin(Interval{1.5, 1.6}).hi, 1);
  EXPECT_LT(sin(Interval{1.5, 1.6}).lo, std::sin(1.5));
  EXPECT_LT(sin(Interval{0, 1}).hi, 1);
  EXPECT_GT(sin(Interval{0, 1}).hi, std::sin(1.0));
  EXPECT_EQ(sin(Interval{4.7, 4.8}).lo, -1);  // 3 pi / 2
  EXPECT_EQ(cos(Interval{-0.1, 0.1}).hi, 1);
  EXPECT_EQ(cos(Interval{3.1, 3.2}).lo, -1);
  EXPECT_LT(cos(Interval{0.1, 3}).hi, 1);
  EXPECT_GT(cos(Interval{0.1, 3}).lo, -1);
  // Ends a few ulps below pi / 2 (the double nearest pi / 2 is below it).
  EXPECT_EQ(sin(Interval{1, kHalfPi}).hi, 1);
  EXPECT_EQ(sin(Interval{1, std::nextafter(kHalfPi, 0)}).hi, 1);
  const Interval full = sin(Interval{1e6, 1e6 + 7});
  EXPECT_EQ(full.lo, -1);
  EXPECT_EQ(full.hi, 1);
  // Near 1e6: sin has a maximum at pi / 2 + 159155 * 2 pi = 1000001.928360493880...
  const double peak = 1000001.9283604939;
  EXPECT_EQ(sin(Interval{peak - 1e-3, peak + 1e-3}).hi, 1);
  EXPECT_LT(sin(Interval{peak + 1e-3, peak + 2e-3}).hi, 1);
}

// Whether [lo, hi] contains phase + k period for an integer k, decided in 50 digits.
bool contains_phase(double lo, double hi, const Big& phase, const Big& period) {
  const Big k = ceil((Big(lo) - phase) / period);
  return phase + k * period <= Big(hi);
}

TEST(Interval, ExtremaAndPolesCloserThanTheReductionErrorAreFound) {
  // Two adjacent doubles around an extremum or a pole, found by a search: reduced with the
  // rounded pi in double precision, without a margin, both ends fall on the same side.
  const Big pi = boost::math::constants::pi<Big>();
  const Interval sin_max{0x1.8aa99ea73e942p+10, 0x1.8aa99ea73e943p+10};
  ASSERT_TRUE(contains_phase(sin_max.lo, sin_max.hi, pi / 2, 2 * pi));
  EXPECT_EQ(sin(sin_max).hi, 1);
  const Interval far_sin_max{0x1.0c4fe1449729bp+20, 0x1.0c4fe1449729cp+20};
  ASSERT_TRUE(contains_phase(far_sin_max.lo, far_sin_max.hi, pi / 2, 2 * pi));
  EXPECT_EQ(sin(far_sin_max).hi, 1);
  const Interval cos_min{0x1.3fcde790c183dp+14, 0x1.3fcde790c183ep+14};
  ASSERT_TRUE(contains_phase(cos_min.lo, cos_min.hi, pi, 2 * pi));
  EXPECT_EQ(cos(cos_min).lo, -1);
  const Interval tan_pole{0x1.6ebb5ad818dp+13, 0x1.6ebb5ad818d01p+13};
  ASSERT_TRUE(contains_phase(tan_pole.lo, tan_pole.hi, pi / 2, pi));
  EXPECT_FALSE(tan(tan_pole).defined);
}

TEST(Interval, TanIsUndefinedAcrossAPole) {
  EXPECT_FALSE(tan(Interval{1.5, 1.6}).defined);
  EXPECT_FALSE(tan(Interval{-1.6, -1.5}).defined);
  EXPECT_FALSE(tan(Interval{4.7, 4.8}).defined);
  // The double nearest pi/2 is below it: [1, that double] holds no pole, and tan there is
  // about 1.633e16 (decided in 1200 bits, not by a margin).
  EXPECT_TRUE(tan(Interval{1, kHalfPi}).defined);
  EXPECT_GT(tan(Interval{1, kHalfPi}).hi, 1.6e16);
  EXPECT_FALSE(tan(Interval{1, std::nextafter(kHalfPi, 2.0)}).defined);
  const Interval t = tan(Interval{0, 1});
  EXPECT_TRUE(t.defined);
  EXPECT_TRUE(t.contains(std::tan(0.5)));
  EXPECT_EQ(t.lo, 0);
  EXPECT_TRUE(tan(Interval{1.6, 4.7}).defined);
}

TEST(Interval, UndefinedPropagates) {
  EXPECT_FALSE(log(Interval{-1, 1}).defined);
  EXPECT_FALSE(log(Interval{0, 1}).defined);
  EXPECT_FALSE(sqrt(Interval{-1, 0}).defined);
  EXPECT_FALSE(sqrt(Interval{-1e-300, 4}).defined);
  EXPECT_FALSE((Interval::point(1) / Interval{-1, 1}).defined);
  EXPECT_FALSE((Interval::point(1) / Interval{0, 1}).defined);
  EXPECT_FALSE(asin(Interval{0, 2}).defined);
  EXPECT_FALSE(acos(Interval{-1.5, 0}).defined);
  EXPECT_FALSE(acosh(Interval{0.5, 2}).defined);
  EXPECT_FALSE(atanh(Interval{0, 1}).defined);
  EXPECT_FALSE(pow(Interval{-1, 2}, Interval::point(0.5)).defined);
  EXPECT_FALSE(pow(Interval{0, 2}, Interval{-1, 1}).defined);
  EXPECT_FALSE(pow(Interval{-1, 2}, Interval::point(-2)).defined);
  EXPECT_TRUE(pow(Interval{0, 2}, Interval{0.5, 1}).defined);

  const Interval undefined = log(Interval{-1, 1});
  EXPECT_FALSE(exp(undefined).defined);
  EXPECT_FALSE(sin(undefined).defined);
  EXPECT_FALSE(abs(undefined).defined);
  EXPECT_FALSE((undefined * Interval::point(0)).defined);
  EXPECT_FALSE((Interval::point(1) + undefined).defined);
  EXPECT_FALSE(pow(undefined, Interval::point(0)).defined);
  EXPECT_FALSE(pow(Interval::point(2), undefined).defined);
  EXPECT_FALSE(pow(Interval::point(2), Interval{2, 2, false}).defined);
  EXPECT_FALSE(max(undefined, Interval::point(1)).defined);
  EXPECT_FALSE(hull(undefined, Interval::point(1)).defined);
  EXPECT_FALSE(compare(undefined, Interval::point(1), Comparison::less).defined);
  EXPECT_FALSE(logical_or(Interval::point(1), undefined).defined);
  // A NaN bound (an undefined constant) is no proof of anything.
  const Interval nan = Interval::point(std::numeric_limits<double>::quiet_NaN());
  EXPECT_FALSE(max(Interval::point(1), nan).defined);
  EXPECT_FALSE(hull(Interval::point(1), nan).defined);
  EXPECT_FALSE(sin(nan).defined);
  EXPECT_FALSE((Interval::point(1) * nan).defined);
}

TEST(Interval, ComparisonsAreDecidedOnlyWhenCertain) {
  const auto expect_truth = [](const Interval& r, double lo, double hi) {
    EXPECT_EQ(r.lo, lo) << show(r);
    EXPECT_EQ(r.hi, hi) << show(r);
  };
  const Interval a{0, 1}, b{2, 3}, c{0, 2}, d{1, 3};
  expect_truth(compare(a, b, Comparison::less), 1, 1);
  expect_truth(compare(c, d, Comparison::less), 0, 1);
  expect_truth(compare(b, a, Comparison::less), 0, 0);
  expect_truth(compare(a, Interval{1, 2}, Comparison::less), 0, 1);
  expect_truth(compare(a, Interval{1, 2}, Comparison::less_equal), 1, 1);
  expect_truth(compare(Interval{1, 2}, a, Comparison::less), 0, 0);
  expect_truth(compare(b, a, Comparison::greater), 1, 1);
  expect_truth(compare(a, b, Comparison::greater_equal), 0, 0);
  expect_truth(compare(Interval{1, 2}, a, Comparison::greater_equal), 1, 1);
  expect_truth(compare(Interval::point(1), Interval::point(1), Comparison::equal), 1, 1);
  expect_truth(compare(Interval::point(1), Interval::point(1), Comparison::not_equal), 0, 0);
  expect_truth(compare(a, a, Comparison::equal), 0, 1);
  expect_truth(compare(a, b, Comparison::equal), 0, 0);
  expect_truth(compare(a, b, Comparison::not_equal), 1, 1);
  expect_truth(compare(c, d, Comparison::not_equal), 0, 1);
}

TEST(Interval, LogicTreatsNonzeroAsTrue) {
  const Interval yes{0.5, 2}, no = Interval::point(0), maybe{0, 1};
  EXPECT_EQ(logical_and(yes, Interval{-3, -1}).lo, 1);
  EXPECT_EQ(logical_and(yes, no).hi, 0);
  EXPECT_EQ(logical_and(maybe, no).hi, 0);
  EXPECT_EQ(logical_and(maybe, yes).lo, 0);
  EXPECT_EQ(logical_and(maybe, yes).hi, 1);
  EXPECT_EQ(logical_or(maybe, yes).lo, 1);
  EXPECT_EQ(logical_or(no, no).hi, 0);
  EXPECT_EQ(logical_or(maybe, no).lo, 0);
  EXPECT_EQ(logical_or(maybe, no).hi, 1);
}

TEST(Interval, HullEntireAndBounded) {
  expect_exactly(hull(Interval{0, 1}, Interval{3, 4}), 0, 4);
  const Interval all = Interval::entire();
  EXPECT_EQ(all.lo, -kInf);
  EXPECT_EQ(all.hi, kInf);
  EXPECT_FALSE(all.defined);
  EXPECT_FALSE(all.bounded());
  EXPECT_TRUE((Interval{0, 1}).bounded());
  EXPECT_FALSE((Interval{0, kInf}).bounded());
  EXPECT_FALSE((Interval{0, 1, false}).bounded());
}

}  // namespace
}  // namespace yieldtrack
