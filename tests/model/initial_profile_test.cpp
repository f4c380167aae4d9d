// A3, make_compatible and Pi(x0) against an independent renewal-equation solver.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "paper_model.h"
#include <yieldtrack/model/errors.h>
#include <yieldtrack/model/initial_profile.h>

namespace yieldtrack {
namespace {

Equilibrium paper() { return Equilibrium::compute(build_model(testing::paper_spec())); }

TEST(InitialProfile, PaperPrintedProfileIsRejectedWithNumbers) {
  const Equilibrium e = paper();
  const AgeFunction x0 = AgeFunction::formula("-0.054*a + exp(-1.30*a)", {}, "x0");
  const A3Check a3 = check_a3(e, x0);
  EXPECT_FALSE(a3.ok);
  EXPECT_LT(a3.minimum, 0.0);
  EXPECT_NEAR(a3.argmin, 2.0, 1e-6);
  EXPECT_NEAR(a3.boundary_value, 1.0, 1e-15);
  EXPECT_NEAR(a3.birth_integral, 0.713, 5e-4);
  EXPECT_NEAR(a3.output, 0.604, 5e-4);  // the paper's x0: <1, x0> = 0.604
  const std::string& m = a3.message;
  EXPECT_NE(m.find("x0 < 0 on about [1.7"), std::string::npos) << m;
  EXPECT_NE(m.find("<k, x0> = 0.713"), std::string::npos) << m;
  EXPECT_NE(m.find("differs from x0(0) = 1"), std::string::npos) << m;
  EXPECT_NE(m.find("make_compatible"), std::string::npos) << m;
  EXPECT_THROW(make_compatible(e, x0), InputError);
}

TEST(InitialProfile, MakeCompatiblePassesA3KeepsOutputAndPositivity) {
  const Equilibrium e = paper();
  for (const char* formula : {"exp(-a)", "1 + a", "exp(-1.3*a) + 0.05", "2 - a + 0.01"}) {
    const AgeFunction x0 = AgeFunction::formula(formula, {}, "x0");
    const A3Check before = check_a3(e, x0);
    const AgeFunction xc = make_compatible(e, x0);
    const A3Check after = check_a3(e, xc);
    EXPECT_TRUE(after.ok) << formula << ": " << after.message;
    EXPECT_GT(after.minimum, 0.0) << formula;
    EXPECT_NEAR(after.output, before.output, 1e-12 * before.output) << formula;
    EXPECT_NEAR(after.boundary_value, after.birth_integral, 1e-10) << formula;
  }
}

TEST(InitialProfile, CompatibleProfileIsUnchanged) {
  const Equilibrium e = paper();
  // x* itself is compatible: x*(0) = <k, x*>.
  const AgeFunction xs = AgeFunction::callable([&](double a) { return e.profile(a); }, "x*");
  EXPECT_TRUE(check_a3(e, xs).ok);
  const AgeFunction xc = make_compatible(e, xs);
  for (double a : {0.0, 0.1, 1.0}) EXPECT_NEAR(xc(a), xs(a), 1e-12);
}

// Independent reference: births B(t) = x(0, t) under D = D* = 1 for the paper's
// system (mu = 0.1, k = k0 a (2 - a), S(a) = e^{-1.1 a}) from the renewal equation
//   B(t) = int_0^min(t,A) k(a) S(a) B(t - a) da + int_t^A k(a) x0(a - t) e^{-1.1 t} da,
// by the trapezoidal rule on a uniform grid; y(t) = int_0^A S(a) B(t - a) da once t > A.
double renewal_output_limit(const AgeFunction& x0, double k0, int per_unit, double horizon) {
  const double A = 2.0, h = 1.0 / per_unit;
  const int na = static_cast<int>(A * per_unit), nt = static_cast<int>(horizon * per_unit);
  auto kernel = [&](double a) { return k0 * a * (2 - a) * std::exp(-1.1 * a); };
  std::vector<double> births(nt + 1);
  for (int n = 0; n <= nt; ++n) {
    const double t = n * h;
    double forcing = 0.0;
    if (t < A) {  // trapezoid on [t, A] with 4x finer steps
      const int m = 4 * (na - n);
      const double step = (A - t) / m;
      for (int i = 0; i <= m; ++i) {
        const double a = t + i * step;
        forcing += (i == 0 || i == m ? 0.5 : 1.0) * step * k0 * a * (2 - a) * x0(a - t);
      }
      forcing *= std::exp(-1.1 * t);
    }
    double memory = 0.0;  // trapezoid over a = j h, j = 1..min(n, na); k(0) = 0
    const int top = std::min(n, na);
    for (int j = 1; j <= top; ++j)
      memory += (j == top ? 0.5 : 1.0) * h * kernel(j * h) * births[n - j];
    births[n] = forcing + memory;
  }
  double y = 0.0;
  for (int j = 0; j <= na; ++j)
    y += (j == 0 || j == na ? 0.5 : 1.0) * h * std::exp(-1.1 * j * h) * births[nt - j];
  return y;
}

TEST(InitialProfile, ProjectionIsTheLongTimeOutputUnderEquilibriumDilution) {
  const Equilibrium e = paper();
  const double k0 = e.model().constants.at("k0");
  const AgeFunction xc = make_compatible(e, AgeFunction::formula("exp(-a)", {}, "x0"));
  const double projection = e.projection([&](double a) { return xc(a); });
  // Trapezoid errors are O(h^2): Richardson from h = 1/100 and 1/200.
  const double coarse = renewal_output_limit(xc, k0, 100, 30.0);
  const double fine = renewal_output_limit(xc, k0, 200, 30.0);
  const double extrapolated = (4 * fine - coarse) / 3;
  EXPECT_NEAR(fine, projection, 1e-3);
  EXPECT_NEAR((coarse - projection) / (fine - projection), 4.0, 0.2);  // second order
  EXPECT_NEAR(extrapolated, projection, 1e-6) << coarse << " " << fine;
}

}  // namespace
}  // namespace yieldtrack
