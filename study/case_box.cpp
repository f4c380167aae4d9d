// A sweep case certified on its box's plants, each plant analysed once per sweep.
#include "study/case_box.h"

#include <algorithm>

#include <yieldtrack/io/json_util.h>
#include <yieldtrack/model/errors.h>
#include <yieldtrack/tracker/asymptotic_rate.h>
#include <yieldtrack/tracker/scenario_analysis.h>

namespace yieldtrack::study {

namespace {

// The certificate of Theorem 1 of `plant` (certify_scenario) with what does
// not depend on the controller taken from the shared analysis.
bool certify_at(const Scenario& plant, const std::string& key, const std::string& validity_key,
                PlantCache& plants, double& rate) {
  const auto analysis = plants.get(key, [&] {
    Scenario equilibria = plant;
    equilibria.plant.plant = "upwind";  // no free output h(t): the certificate needs none
    return analyse_scenario(equilibria, true);
  });
  const PrecomputedPlant& p = *analysis->plant;
  const auto validity = plants.validity(validity_key, [&] {
    return check_validity(*plant.reference, p.simulated->dilution(), plant.model.dilution_min,
                          plant.model.dilution_max, plant.validity);
  });
  ScenarioCertificateOptions options;
  options.known_plant_equilibrium = p.simulated;
  options.known_assumptions = analysis->with_b3;
  options.known_b3_margins = analysis->b3_margins;
  options.known_asymptotic_rate =
      asymptotic_rate(*p.spectrum, plant.controller.gains, plant.controller.sample_period);
  const Certificate c = certify_scenario(plant, options, validity.get()).certificate;
  rate = c.valid ? c.rate : 0.0;
  return c.valid;
}

}  // namespace

BoxCertificates box_certificates(const Scenario& boxed, const BoxSampleOptions& sample,
                                 const std::string& plant_key, const std::string& validity_key,
                                 PlantCache& plants) {
  const Uncertainty& u = *boxed.uncertainty;
  BoxCertificates out;
  bool first = true;
  for (const Constants& theta : box_plants(u, sample.samples, sample.seed)) {
    double rate = 0;
    try {
      const std::string at = "\nbox plant " + io::Json(theta).dump();
      // The plant's D* depends on the plant key's blocks, the reference on the validity key's.
      out.certified += certify_at(scenario_at(boxed, theta), plant_key + at,
                                  plant_key + "\n" + validity_key + at, plants, rate)
                           ? 1
                           : 0;
    } catch (const InputError& e) {
      refuse_box_plant(u, theta, "certified", e);
    }
    out.worst_rate = first ? rate : std::min(out.worst_rate, rate);
    first = false;
    ++out.plants;
  }
  return out;
}

}  // namespace yieldtrack::study
