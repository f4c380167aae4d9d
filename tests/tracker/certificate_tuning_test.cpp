// tune_gains: the guaranteed rate and the simulated ISE improve, and the tuned
// gains keep a valid certificate.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>

#include "tests/tracker/certificate_paper.h"
#include <yieldtrack/model/age_model.h>
#include <yieldtrack/model/equilibrium.h>
#include <yieldtrack/model/errors.h>
#include <yieldtrack/model/references.h>
#include <yieldtrack/model/validity.h>
#include <yieldtrack/tracker/tuning.h>

namespace yieldtrack {
namespace {

using testing_paper::paper_equilibrium;

CertificateReference reference_data(const YieldReference& ref) {
  return certificate_reference(check_validity(ref, paper_equilibrium().dilution(), 0.5, 1.5));
}

// int_0^T e^2 dt of the loop from x0 = x* (h~ = 1), by RK4 on (theta~, z1, z2) with
// the paper's law written out, trapezoid on the output grid.
double ise_from_equilibrium(const ControllerGains& g, const YieldReference& ref,
                            const ClosedLoopOptions& loop) {
  auto rhs = [&](double t, const Eigen::Vector3d& x) {
    double e = -x(0) - std::log(ref.value(t)), ff = -ref.log_derivative(t);
    double d = std::clamp(ff + x(2) + g.gamma * e, 0.5, 1.5);
    return Eigen::Vector3d(d - 1.0, -g.l1 * x(1) + x(2) + g.l1 * e + ff - d,
                           -g.l2 * x(1) + g.l2 * e);
  };
  Eigen::Vector3d x(0, 0, 0.5);  // theta~ = 0, z0 = (0, 0.5)
  const int substeps = 200;
  double h = loop.output_step / substeps, ise = 0, previous = std::pow(std::log(ref.value(0)), 2);
  int outputs = static_cast<int>(std::lround(loop.horizon / loop.output_step));
  for (int k = 0; k < outputs; ++k) {
    for (int i = 0; i < substeps; ++i) {
      double t = k * loop.output_step + i * h;
      Eigen::Vector3d k1 = rhs(t, x), k2 = rhs(t + h / 2, x + h / 2 * k1),
                      k3 = rhs(t + h / 2, x + h / 2 * k2), k4 = rhs(t + h, x + h * k3);
      x += h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
    }
    double e = -x(0) - std::log(ref.value((k + 1) * loop.output_step));
    ise += 0.5 * loop.output_step * (previous + e * e);
    previous = e * e;
  }
  return ise;
}

TEST(CertificateTuning, GuaranteedRateImprovesWhenTheObserverBinds) {
  ConstantReference ref(1.0);  // mu1 = min(2, gamma) * min{1, 0.5, 0.5} = 1: beta1 binds
  CertificateModel model = certificate_model(paper_equilibrium());
  TuningOptions options;
  options.max_evaluations = 150;
  int lines = 0;
  options.progress = [&lines](const std::string&) { ++lines; };
  TuningResult r = tune_gains(model, reference_data(ref), ControllerGains{2, 4, 8}, options);
  EXPECT_EQ(r.initial_certificate.binding, "observer");
  EXPECT_GT(r.best_objective, 1.2 * r.initial_objective);
  EXPECT_TRUE(r.best_certificate.valid);
  EXPECT_GE(r.best.l1, options.l1.min);
  EXPECT_LE(r.best.l2, options.l2.max);
  EXPECT_GT(lines, 0);
  // never above the gain-independent internal term
  EXPECT_LE(r.best_certificate.rate_supremum, r.best_certificate.terms.internal + 1e-12);
}

TEST(CertificateTuning, GuaranteedRateCappedByTheReferenceMargin) {
  PolynomialTransitionReference ref(1, 3, 5);
  CertificateModel model = certificate_model(paper_equilibrium());
  TuningOptions options;
  options.use_supremum = true;
  options.max_evaluations = 80;
  TuningResult r = tune_gains(model, reference_data(ref), ControllerGains{2, 4, 8}, options);
  // mu1 <= 2 * margin_lower whatever the gains: the initial gains are already optimal
  double cap = 2 * r.initial_certificate.margin_lower;
  EXPECT_NEAR(r.initial_objective, cap, 1e-9);
  EXPECT_LE(r.best_objective, cap + 1e-12);
  EXPECT_TRUE(r.best_certificate.valid);
}

TEST(CertificateTuning, SimulatedIseImprovesWithValidCertificate) {
  auto ref = std::make_shared<PolynomialTransitionReference>(1, 3, 5);
  CertificateModel model = certificate_model(paper_equilibrium());
  ClosedLoopOptions loop;
  loop.horizon = 12;
  loop.output_step = 0.05;
  loop.tolerance = 1e-8;
  AgeFunction x0 =
      AgeFunction::callable([](double a) { return paper_equilibrium().profile(a); }, "x*");
  GainObjective ise = exact_plant_objective(paper_equilibrium(), x0, ref, ControllerOptions{},
                                            DilutionBounds{0.5, 1.5}, loop);
  TuningOptions options;
  options.objective = TuningOptions::Objective::kSimulated;
  options.max_evaluations = 60;

  TuningResult r = tune_gains(model, reference_data(*ref), ControllerGains{2, 4, 8}, options, ise);
  EXPECT_FALSE(r.maximise);
  EXPECT_LT(r.best_objective, 0.95 * r.initial_objective);
  // the tuned ISE from an independent simulation: from x0 = x* the free output
  // is h~ = 1, so y = exp(-theta~) and the loop is the 3-state ODE alone.
  EXPECT_NEAR(ise_from_equilibrium(r.best, *ref, loop), r.best_objective, 1e-6 * r.best_objective);
  EXPECT_TRUE(r.best_certificate.valid);
}

TEST(CertificateTuning, BadRangesAreInputErrors) {
  TuningOptions options;
  options.l1 = {5, 1};
  EXPECT_THROW(validate_tuning(options), InputError);
  options.l1 = {0, 1};
  EXPECT_THROW(validate_tuning(options), InputError);
}

std::string tuning_field(const TuningOptions& options) {
  try {
    validate_tuning(options);
  } catch (const InputError& e) {
    return e.field();
  }
  return "";
}

TEST(CertificateTuning, EachOptionRuleNamesItsField) {
  EXPECT_EQ(tuning_field(tuning_options("guaranteed")), "");
  TuningOptions o = tuning_options("simulated");
  EXPECT_EQ(o.objective, TuningOptions::Objective::kSimulated);
  o.max_evaluations = 0;
  EXPECT_EQ(tuning_field(o), "tuning.max_evaluations");
  o = tuning_options("guaranteed");
  o.certificate.target_fraction = 1.5;  // the certificate's own rules are checked too
  EXPECT_EQ(tuning_field(o), "target_fraction");
  try {
    tuning_options("fastest");
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "tuning.objective");
  }
}

}  // namespace
}  // namespace yieldtrack
