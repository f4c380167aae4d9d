// `certify` on the paper's trial system (gamma = 2, l = (4, 8), transition
// 1 -> 3 in 5): target under 50 ms.
//   BM_CertifyFromSpec      model build + calibration, D*, validity (B2), B3 / sigma_max,
//                           beta1 over (p1, p2), parameter choice and the trade-off table
//   BM_CertificateOnly      the certificate for a prepared model and reference
//   BM_ObserverOptimisation beta1 maximised over (p1, p2) alone
#include <benchmark/benchmark.h>

#include "tests/tracker/certificate_paper.h"
#include <yieldtrack/model/age_model.h>
#include <yieldtrack/model/equilibrium.h>
#include <yieldtrack/model/references.h>
#include <yieldtrack/model/validity.h>
#include <yieldtrack/tracker/certificate.h>

namespace {

using namespace yieldtrack;

using testing_paper::paper_spec;

void BM_CertifyFromSpec(benchmark::State& state) {
  PolynomialTransitionReference ref(1, 3, 5);
  for (auto _ : state) {
    Equilibrium eq = Equilibrium::compute(build_model(paper_spec()));
    ValidityReport v = check_validity(ref, eq.dilution(), 0.5, 1.5);
    Certificate c = compute_certificate(eq, v, ControllerGains{2, 4, 8});
    benchmark::DoNotOptimize(c.rate);
  }
}
BENCHMARK(BM_CertifyFromSpec)->Unit(benchmark::kMillisecond);

void BM_CertificateOnly(benchmark::State& state) {
  Equilibrium eq = Equilibrium::compute(build_model(paper_spec()));
  PolynomialTransitionReference ref(1, 3, 5);
  CertificateModel model = certificate_model(eq);
  CertificateReference reference =
      certificate_reference(check_validity(ref, eq.dilution(), 0.5, 1.5));
  for (auto _ : state) {
    Certificate c = compute_certificate(model, reference, ControllerGains{2, 4, 8});
    benchmark::DoNotOptimize(c.rate);
  }
}
BENCHMARK(BM_CertificateOnly)->Unit(benchmark::kMillisecond);

void BM_ObserverOptimisation(benchmark::State& state) {
  for (auto _ : state) {
    ObserverOptimum o = optimise_observer(4, 8);
    benchmark::DoNotOptimize(o.best.beta1);
  }
}
BENCHMARK(BM_ObserverOptimisation)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
