// The certificate on the plants of an uncertainty box: vertices and a seeded
// interior sample, one certificate per plant on a few threads.
#include <algorithm>
#include <random>

#include "tracker/parallel_for.h"
#include <yieldtrack/model/errors.h>
#include <yieldtrack/tracker/robust_certificate.h>

namespace yieldtrack {

void validate(const BoxSampleOptions& o) {
  if (o.samples < 0 || o.samples > 100000)
    throw InputError("samples", std::to_string(o.samples), "must be an integer in [0, 100000]");
  if (o.threads < 0) throw InputError("threads", std::to_string(o.threads), "must be >= 0");
  if (o.proof.max_boxes < 0)
    throw InputError("proof_boxes", std::to_string(o.proof.max_boxes), "must be >= 0");
  if (o.proof.max_cells < 256 || o.proof.max_cells > (1 << 20))
    throw InputError("proof_cells", std::to_string(o.proof.max_cells), "must be in [256, 1048576]");
}

std::vector<Constants> box_plants(const Uncertainty& u, int samples, unsigned seed) {
  std::vector<Constants> plants = box_vertices(u);
  std::mt19937 generator(seed);
  for (int i = 0; i < samples; ++i) {
    Constants plant;
    for (const auto& [name, range] : u.constants)
      plant[name] = std::uniform_real_distribution<double>(range.lo, range.hi)(generator);
    plants.push_back(plant);
  }
  return plants;
}

Scenario scenario_at(const Scenario& boxed, const Constants& theta) {
  Scenario plant = boxed;
  plant.uncertainty.reset();
  plant.plant_model = model_at(boxed.simulated_model(), theta);
  return plant;
}

void refuse_box_plant(const Uncertainty& u, const Constants& theta, const std::string& done,
                      const InputError& e) {
  throw InputError(u.path, box_text(u),
                   "the plant at " + plant_text(u, theta) + " cannot be " + done + ": " + e.what());
}

namespace {

PlantCertificate certify_plant(const Scenario& scenario, const Uncertainty& u, const Constants& at,
                               const ScenarioCertificateOptions& options) {
  const Scenario plant = scenario_at(scenario, at);
  ScenarioCertificateOptions one = options;
  one.check_simulation = false;
  one.known_plant_equilibrium.reset(), one.known_assumptions.reset();
  one.known_asymptotic_rate.reset(), one.known_b3_margins.reset();
  try {
    const ScenarioCertificate c = certify_scenario(plant, one);
    return {at, c.certificate.valid, c.certificate.valid ? c.certificate.rate : 0.0,
            c.certificate.terms.internal};
  } catch (const InputError& e) {
    refuse_box_plant(u, at, "certified", e);
  }
}

}  // namespace

RobustCertificate certify_over_box(const Scenario& scenario, const Uncertainty& u,
                                   const ScenarioCertificateOptions& options,
                                   const BoxSampleOptions& robust) {
  validate(robust);
  validate(u, scenario.simulated_model());
  const std::vector<Constants> plants = box_plants(u, robust.samples, robust.seed);
  RobustCertificate out;
  out.plants = static_cast<int>(plants.size());
  out.each.resize(plants.size());
  for_each_index(out.plants, thread_count(robust.threads, out.plants),
                 [&](int i) { out.each[i] = certify_plant(scenario, u, plants[i], options); });
  out.worst_rate = out.each.front().rate, out.worst_at = out.each.front().at;
  for (const PlantCertificate& p : out.each) {
    out.certified += p.valid ? 1 : 0;
    if (p.rate < out.worst_rate) out.worst_rate = p.rate, out.worst_at = p.at;
  }
  out.message = "certified for " + std::to_string(out.certified) + " of " +
                std::to_string(out.plants) + " plants; worst L = " + format_number(out.worst_rate) +
                " at " + plant_text(u, out.worst_at) + "; ";
  if (robust.proof.max_boxes > 0) {
    std::vector<double> sigma_max;
    for (const PlantCertificate& p : out.each) sigma_max.push_back(p.sigma_max);
    out.proof = prove_rate_over_box(scenario, u, sigma_max, out.certified == out.plants,
                                    options.certificate, robust.proof);
    out.proven = out.proof->proven;
  }
  if (out.proven)
    out.message += out.proof->message;
  else
    out.message += "certified on " + std::to_string(out.plants) + " sampled plants, " +
                   (out.proof ? out.proof->message : "not proven for the box (proof not tried)");
  return out;
}

}  // namespace yieldtrack
