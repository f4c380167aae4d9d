// The rate proven over an uncertainty box, checked plant by plant: the
// paper's system with k0 and mu uncertain, where k~ = k0 a (2 - a) e^{-c a},
// c = D* + mu, has its Lotka-Sharpe integral in closed form. At random plants
// of the box (seeded, not the plants certify_over_box samples):
//   - D* (closed form + bisection, written here) lies in the proven ranges of
//     the box and of a sub-box away from the nominal plant;
//   - the weighted B3 integral (composite Simpson on 20000 cells, written
//     here) lies in the enclosure over the box;
//   - the certificate with the box's parameters (sigma, M, alpha1) fixed is
//     VALID with a rate at least the proven one.
// A sigma that some plants of the box cannot take (above their sigma_max) is
// not proven, however many sub-boxes it is given.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <random>

#include "tests/tracker/paper_box.h"
#include <yieldtrack/model/assumptions.h>
#include <yieldtrack/model/b3_enclosure.h>
#include <yieldtrack/model/equilibrium_enclosure.h>
#include <yieldtrack/model/references.h>
#include <yieldtrack/tracker/box_certificate.h>
#include <yieldtrack/tracker/robust_certificate.h>

namespace yieldtrack {
namespace {

// int_0^2 (2a - a^2) e^{-c a} da in closed form.
double lotka_sharpe_moment(double c) {
  const auto antiderivative = [c](double a) {
    const double i1 = -std::exp(-c * a) * (a / c + 1 / (c * c));
    const double i2 = -std::exp(-c * a) * (a * a / c + 2 * a / (c * c) + 2 / (c * c * c));
    return 2 * i1 - i2;
  };
  return antiderivative(2) - antiderivative(0);
}

// D*: k0 * moment(D + mu) = 1, by bisection (the moment falls with c).
double closed_form_dilution(double k0, double mu) {
  double lo = -mu + 1e-9, hi = 10;
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    (k0 * lotka_sharpe_moment(mid + mu) > 1 ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

// A shape constant: mu = 0.1 + m1 a, so k~ = k0 a (2 - a) e^{-(D* + 0.1) a - m1 a^2 / 2}
// changes its shape (not only its scale) with m1.
AgeModel shape_model() {
  ModelSpec spec;
  spec.age_max = 2.0;
  spec.mortality = {"0.1 + m1*a", {}, {}, "mortality"};
  spec.birth_kernel = {"k0*a*(2-a)", {}, {}, "birth_kernel"};
  spec.output_weight = {"1", {}, {}, "output_weight"};
  spec.constants = {{"m1", 0.2}, {"k0", 2.2}};
  spec.dilution_min = 0.5;
  spec.dilution_max = 1.5;
  return build_model(spec);
}

constexpr int kSimpsonCells = 20000;

double simpson_weight(int i) { return i == 0 || i == kSimpsonCells ? 1 : i % 2 ? 4 : 2; }

// k~ of shape_model at D on the Simpson nodes of [0, 2].
std::vector<double> shape_kernel(double k0, double m1, double dilution) {
  std::vector<double> kt(kSimpsonCells + 1);
  for (int i = 0; i <= kSimpsonCells; ++i) {
    const double a = 2.0 * i / kSimpsonCells;
    kt[i] = k0 * a * (2 - a) * std::exp(-(dilution + 0.1) * a - 0.5 * m1 * a * a);
  }
  return kt;
}

double simpson_sum(const std::vector<double>& f) {
  double total = 0;
  for (int i = 0; i <= kSimpsonCells; ++i) total += simpson_weight(i) * f[i];
  return total * (2.0 / kSimpsonCells) / 3;
}

// D* of shape_model: int k~ = 1 by bisection in D.
double shape_dilution(double k0, double m1) {
  double lo = -0.1, hi = 10;
  for (int i = 0; i < 80; ++i) {
    const double mid = 0.5 * (lo + hi);
    (simpson_sum(shape_kernel(k0, m1, mid)) > 1 ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

// The weighted B3 integral int_0^2 e^{sigma a} |k~ - lambda T/m| by composite
// Simpson, T(a) = int_a^2 k~ by the trapezoid rule on the same nodes.
double shape_b3(double k0, double m1, double sigma, double lambda) {
  const std::vector<double> kt = shape_kernel(k0, m1, shape_dilution(k0, m1));
  const double h = 2.0 / kSimpsonCells;
  std::vector<double> moment(kt.size()), tail(kt.size(), 0.0), f(kt.size());
  for (int i = 0; i <= kSimpsonCells; ++i) moment[i] = i * h * kt[i];
  const double mean = simpson_sum(moment);
  for (int i = kSimpsonCells; i-- > 0;) tail[i] = tail[i + 1] + 0.5 * h * (kt[i] + kt[i + 1]);
  for (int i = 0; i <= kSimpsonCells; ++i)
    f[i] = std::exp(sigma * i * h) * std::abs(kt[i] - lambda * tail[i] / mean);
  return simpson_sum(f);
}

TEST(BoxCertificate, TheProvenRateHoldsAtRandomPlantsWithTheBoxParameters) {
  const Scenario s = testing::paper_startup_scenario();
  const RobustCertificate robust = certify_over_box(s, testing::paper_k0_mu_box());
  ASSERT_TRUE(robust.proof);
  const BoxRateProof& p = *robust.proof;
  ASSERT_TRUE(p.proven) << p.message;
  EXPECT_TRUE(robust.proven);
  EXPECT_GT(p.rate, 0);
  EXPECT_LE(p.rate, robust.worst_rate);
  EXPECT_NE(robust.message.find("proven for the box: L >= "), std::string::npos);
  ScenarioCertificateOptions fixed;
  fixed.certificate.sigma = p.sigma, fixed.certificate.M = p.M;
  fixed.certificate.alpha1 = p.alpha1;
  for (const Constants& at : box_plants(testing::paper_k0_mu_box(), 20, 7)) {
    const double d = closed_form_dilution(at.at("k0"), at.at("mu"));
    EXPECT_TRUE(p.equilibrium_dilution.contains(d)) << d;
    Scenario plant = s;
    plant.plant_model = model_at(s.model, at);
    const Certificate c = certify_scenario(plant, fixed).certificate;
    ASSERT_TRUE(c.valid) << at.at("k0") << " " << at.at("mu");
    EXPECT_GE(c.rate, p.rate * (1 - 1e-12));
  }
}

TEST(BoxCertificate, SubBoxEnclosuresContainIndependentlyComputedValues) {
  const AgeModel model = shape_model();
  Uncertainty sub;  // away from the nominal plant (m1 = 0.2, k0 = 2.2)
  sub.constants = {{"k0", {2.24, 2.25}}, {"m1", {0.40, 0.41}}};
  const std::optional<Interval> d = enclose_equilibrium_on(model, sub, 64);
  ASSERT_TRUE(d);
  const Equilibrium nominal = Equilibrium::compute(model);
  const double sigma = 0.3;
  const Constants centre{{"k0", 2.245}, {"m1", 0.405}};
  const double lambda = minimise_b3(Equilibrium::compute(model_at(model, centre)), sigma).lambda;
  B3EnclosureOptions cells;
  cells.width = 0.02, cells.max_cells = 1 << 14;
  const B3Enclosure e = enclose_b3_integral(nominal, box_intervals(sub), *d, sigma, lambda, cells);
  ASSERT_TRUE(e.proven);
  double d_lo = 1e300, d_hi = -1e300;
  for (const Constants& at : box_plants(sub, 4, 3)) {
    const double dilution = shape_dilution(at.at("k0"), at.at("m1"));
    d_lo = std::min(d_lo, dilution), d_hi = std::max(d_hi, dilution);
    EXPECT_TRUE(d->contains(dilution)) << dilution;
    const double b3 = shape_b3(at.at("k0"), at.at("m1"), sigma, lambda);
    EXPECT_TRUE(e.integral.contains(b3))
        << b3 << " not in [" << e.integral.lo << ", " << e.integral.hi << "]";
  }
  // Not everything: the D* enclosure is near the sampled range and leaves out
  // the nominal plant (outside the sub-box); the B3 enclosure's excess (the
  // box's, not the cells') shrinks with the sub-box.
  EXPECT_LT(d->hi - d->lo, 2 * (d_hi - d_lo) + 1e-3);
  EXPECT_FALSE(d->contains(shape_dilution(2.2, 0.2)));
  Uncertainty smaller;
  smaller.constants = {{"k0", {2.2445, 2.2455}}, {"m1", {0.4045, 0.4055}}};
  const B3Enclosure narrow =
      enclose_b3_integral(nominal, box_intervals(smaller),
                          *enclose_equilibrium_on(model, smaller, 64), sigma, lambda, cells);
  ASSERT_TRUE(narrow.proven);
  EXPECT_TRUE(narrow.integral.contains(shape_b3(2.245, 0.405, sigma, lambda)));
  EXPECT_LT(narrow.integral.hi - narrow.integral.lo, 0.5 * (e.integral.hi - e.integral.lo));
}

TEST(BoxCertificate, ASigmaSomePlantsCannotTakeIsNotProven) {
  const Scenario s = testing::paper_startup_scenario();
  const Uncertainty u = testing::paper_k0_mu_box();
  // sigma_max of the box's vertices: the largest is above the least.
  std::vector<double> sigma_max;
  for (const Constants& v : box_vertices(u))
    sigma_max.push_back(check_b3(Equilibrium::compute(model_at(s.model, v))).sigma_max);
  const double largest = *std::max_element(sigma_max.begin(), sigma_max.end());
  const double least = *std::min_element(sigma_max.begin(), sigma_max.end());
  ASSERT_LT(least, 0.99 * largest);
  CertificateOptions options;
  options.sigma = 0.5 * (least + largest);  // above the least plant's sigma_max
  BoxProofOptions proof;
  proof.max_boxes = 200;
  const BoxRateProof p = prove_rate_over_box(s, u, {largest}, true, options, proof);
  EXPECT_FALSE(p.proven);
  EXPECT_EQ(p.rate, 0);
  EXPECT_NE(p.message.find("not proven for the box"), std::string::npos) << p.message;
  // The same sigma below every plant's sigma_max is proven.
  options.sigma = 0.5 * least;
  EXPECT_TRUE(prove_rate_over_box(s, u, sigma_max, true, options, proof).proven);
}

TEST(BoxCertificate, NotProvenWhenASampledPlantIsNotCertified) {
  const BoxRateProof p = prove_rate_over_box(testing::paper_startup_scenario(),
                                             testing::paper_k0_mu_box(), {0.3}, false);
  EXPECT_FALSE(p.proven);
  EXPECT_NE(p.message.find("not every sampled plant is certified"), std::string::npos);
}

}  // namespace
}  // namespace yieldtrack
