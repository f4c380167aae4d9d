// The certificate of Theorem 1 over an uncertainty box (docs/design_loop.md):
// the scenario's reference and controller certified on each plant theta of a
// finite set (the box's 2^n vertices and `samples` interior plants drawn
// uniformly with a seeded generator), the plant being the scenario's
// simulated model with theta's constants (model_at). Reported: how many
// plants, how many certified (VALID), the least rate L over them (0 for a
// plant whose certificate is not valid) and the plant where it is least.
//
// A sample proves nothing between its plants. When every sampled plant is
// certified, the rate is then proven for the whole box where it can be
// (tracker/box_certificate.h: D* and the weighted B3 inequality enclosed over
// sub-boxes): `proven` is true and `proof.rate` is a lower bound of L for
// every plant of the box. Otherwise the text says "certified on N sampled
// plants, not proven for the box" and why.
//
// Thread safety: certify_over_box keeps no state and may be called from any
// thread; it runs the plants on its own threads (each certificate is
// computed independently from immutable inputs).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <yieldtrack/model/errors.h>
#include <yieldtrack/model/uncertainty.h>
#include <yieldtrack/tracker/box_certificate.h>
#include <yieldtrack/tracker/certificate_scenario.h>

namespace yieldtrack {

struct BoxSampleOptions {
  int samples = 16;   // interior plants beside the vertices
  unsigned seed = 1;  // of the interior sample
  int threads = 0;    // 0: std::thread::hardware_concurrency()
  // certify_over_box: the proof over the box (box_certificate.h); max_boxes 0: not tried
  BoxProofOptions proof;
};

// InputError naming the field unless samples in [0, 100000], threads >= 0.
void validate(const BoxSampleOptions& options);

struct PlantCertificate {
  Constants at;  // theta
  bool valid = false;
  double rate = 0;       // L(y_ref) when valid, else 0
  double sigma_max = 0;  // sigma_max(theta) of the weighted B3 inequality
};

struct RobustCertificate {
  int plants = 0;     // vertices + samples
  int certified = 0;  // plants with a VALID certificate
  double worst_rate = 0;
  Constants worst_at;
  bool proven = false;                 // proof.proven (see above)
  std::optional<BoxRateProof> proof;   // when tried (proof.max_boxes > 0)
  std::vector<PlantCertificate> each;  // in the order of box_plants()
  // "certified for n of N plants; worst L = ... at ...; " and "proven for the
  // box: L >= ..." or "certified on N sampled plants, not proven for the box: ..."
  std::string message;
};

// The vertices, then `samples` plants drawn uniformly in the box (std::mt19937 seeded
// with `seed`, one uniform per constant in name order).
std::vector<Constants> box_plants(const Uncertainty& uncertainty, int samples, unsigned seed);

// The scenario on the plant theta of its box: the simulated model with
// theta's constants (model_at), the controller's model and everything else
// as in `boxed`, no box.
Scenario scenario_at(const Scenario& boxed, const Constants& theta);

// The InputError on the box (its path and text) for its plant theta that
// cannot be `done` ("certified", "run"), with the plant's own error.
[[noreturn]] void refuse_box_plant(const Uncertainty& u, const Constants& theta,
                                   const std::string& done, const InputError& e);

// The certificate on every plant of box_plants (options.check_simulation is
// not used here). A plant breaking A1, A2 or B1 is an InputError naming it.
RobustCertificate certify_over_box(const Scenario& scenario, const Uncertainty& uncertainty,
                                   const ScenarioCertificateOptions& options = {},
                                   const BoxSampleOptions& robust = {});

}  // namespace yieldtrack
