// A lower bound of the certified rate L(y_ref) proven for EVERY plant theta of
// an uncertainty box Theta (docs/design_loop.md), not only sampled ones.
//
// Of the certificate's terms (docs/certificate.md) only two depend on the
// plant: mu1 through D*(theta), and the weighted B3 inequality
//   I(theta; sigma, lambda) = int_0^A e^{sigma a} |k~ - lambda T/m| da < 1,
// which decides whether sigma < sigma_max(theta). The observer's constants
// (beta1, beta2, K1, K2), mu2 and the feedback constant depend on the gains,
// the dilution bounds and A only. So with the analysis parameters (sigma, M,
// alpha1, p1, p2) fixed for the whole box:
//   1. D*(Theta) in [D*_lo, D*_hi] is proven (enclose_equilibrium, with A1
//      and B1 for every plant); mu1 is concave in D*, so its least value over
//      the box is min(mu1(D*_lo), mu1(D*_hi)), and B2 holds for every plant
//      when both are positive (the reference's sup and inf of y_ref'/y_ref are
//      proven and do not depend on the plant);
//   2. the certificate is computed for that least mu1 and for sigma_max =
//      the least sigma_max of the sampled plants (times a cap, lowered when
//      step 3 fails): it fixes sigma, M, alpha1 and gives L_box;
//   3. I(theta; sigma, lambda_B) < 1 is proven for every theta in every
//      sub-box B of a partition of Theta, by branch and bound: on B, D* is
//      enclosed (enclose_equilibrium_on), lambda_B is the best lambda of B's
//      centre plant, and the Riemann enclosure of I with the constants as
//      intervals (enclose_b3_integral over a box) must lie below 1; otherwise
//      B is split along its widest constant (relative to the box).
// Then every plant of Theta has a valid certificate with these parameters
// (lambda = lambda_B of its sub-box) and rate >= L_box. The rate does not
// depend on x0; A3 (x0 > 0 and compatible with the plant's (BC)) is a
// property of the initial profile, checked on the sampled plants.
//
// Not proven (with the reason) when a sampled plant is not certified, the
// reference's class Y is not proven, the model is computed on an effective
// support shorter than its written age axis, or the sub-box budget runs out.
//
// Thread safety: a pure function of its arguments; safe from any thread.
#pragma once

#include <string>
#include <vector>

#include <yieldtrack/expr/interval.h>
#include <yieldtrack/model/uncertainty.h>
#include <yieldtrack/tracker/certificate_scenario.h>

namespace yieldtrack {

struct BoxProofOptions {
  int max_boxes = 64;    // sub-boxes of the B3 branch and bound, over all attempts
  int max_cells = 4096;  // age cells of one sub-box's enclosure at most
};

struct BoxRateProof {
  bool proven = false;
  double rate = 0;  // L_box: proven for every plant of the box (0 when not proven)
  double sigma = 0, M = 0, alpha1 = 0;  // the analysis parameters shared by the box
  double sigma_max_sampled = 0;         // the least sigma_max of the sampled plants
  Interval equilibrium_dilution;        // the proven D* range [lo, hi]
  int sub_boxes = 0;                    // enclosures of the B3 branch and bound
  std::string message;                  // what is proven, or what is not and why
};

// `sampled_sigma_max` and `sampled_valid` are the sampled plants'
// sigma_max(theta) and validity (certify_over_box).
BoxRateProof prove_rate_over_box(const Scenario& scenario, const Uncertainty& uncertainty,
                                 const std::vector<double>& sampled_sigma_max, bool sampled_valid,
                                 const CertificateOptions& options = {},
                                 const BoxProofOptions& proof = {});

}  // namespace yieldtrack
