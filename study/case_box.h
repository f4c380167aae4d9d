// The certificates of one sweep case on the plants of its uncertainty box,
// with the plants' analyses shared across the cases.
//
// certify_over_box (tracker/robust_certificate.h) certifies the case on each
// plant theta of box_plants(): the case's scenario with the simulated model's
// constants at theta (model_at). A plant's equilibrium, A1-A3, B3 (and its
// margins per sigma), the rightmost roots of its spectrum and the
// reference's validity for its D* depend on theta and on the blocks a gain
// does not enter, so a gain study computes them once per plant (in the
// PlantCache, keyed by the case's plant key and theta) and each case then
// computes the certificate of Theorem 1 alone: the same certificate, number
// for number, as certify_over_box computes from scratch.
//
// Thread safety: box_certificates may be called from many threads at once
// with one shared PlantCache.
#pragma once

#include <string>

#include <yieldtrack/study/plant_cache.h>
#include <yieldtrack/tracker/robust_certificate.h>

namespace yieldtrack::study {

struct BoxCertificates {
  int plants = 0, certified = 0;  // of box_plants(); VALID certificates
  double worst_rate = 0;          // the least L, 0 for a plant not VALID
};

// `boxed` has an uncertainty box; `plant_key` is what the case's plant
// depends on and `validity_key` what its reference's validity depends on
// (the keys of its PlantCache entries). InputError naming the box and the
// plant for a plant that cannot be certified (as certify_over_box).
BoxCertificates box_certificates(const Scenario& boxed, const BoxSampleOptions& sample,
                                 const std::string& plant_key, const std::string& validity_key,
                                 PlantCache& plants);

}  // namespace yieldtrack::study
