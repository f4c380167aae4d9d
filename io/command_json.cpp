#include <yieldtrack/io/certificate_json.h>
#include <yieldtrack/io/command_json.h>
#include <yieldtrack/io/result_json.h>
#include <yieldtrack/io/scenario_blocks.h>
#include <yieldtrack/tracker/certificate_coverage.h>

namespace yieldtrack::io {

Json certificate_coverage_to_json(const CertificateCoverage& coverage) {
  return {{"run", coverage.covers_run},
          {"law", "feedback"},
          {"not_covered", coverage.not_covered},
          {"note", coverage.covers_run
                       ? "the certificate is about this run"
                       : "the certificate is about the feedback law on this reference and plant, "
                         "not about this run"}};
}

Json verification_output_json(const VerificationResult& result, const Scenario& scenario,
                              const Certificate& certificate, bool series_values) {
  Json json = verification_to_json(result, scenario, series_values);
  add_certificate(json, certificate_to_json(certificate));
  json["certificate_covers"] = certificate_coverage_to_json(certificate_coverage(scenario));
  return json;
}

Json robust_certificate_json(const RobustCertificate& robust) {
  Json each = Json::array();
  for (const PlantCertificate& p : robust.each)
    each.push_back(
        {{"at", p.at}, {"valid", p.valid}, {"rate", p.rate}, {"sigma_max", p.sigma_max}});
  Json json = {{"plants", robust.plants},
               {"certified", robust.certified},
               {"worst_rate", robust.worst_rate},
               {"worst_at", robust.worst_at},
               {"proven", robust.proven},
               {"message", robust.message},
               {"each", each}};
  if (robust.proof) json["proof"] = box_rate_proof_json(*robust.proof);
  return json;
}

Json box_rate_proof_json(const BoxRateProof& p) {
  Json json = {{"proven", p.proven},
               {"rate", p.rate},
               {"sigma_max_sampled", p.sigma_max_sampled},
               {"sub_boxes", p.sub_boxes},
               {"message", p.message}};
  if (p.equilibrium_dilution.hi > 0)
    json["equilibrium_interval"] = {p.equilibrium_dilution.lo, p.equilibrium_dilution.hi};
  if (p.sigma > 0) json["parameters"] = {{"sigma", p.sigma}, {"M", p.M}, {"alpha1", p.alpha1}};
  return json;
}

Json robust_verification_json(const RobustVerification& robust) {
  Json each = Json::array();
  for (const BoxPlantRun& p : robust.each)
    each.push_back({{"at", p.at},
                    {"final_error", p.final_error},
                    {"settling_time", p.settling_time ? Json(*p.settling_time) : Json(nullptr)},
                    {"time_outside_capacity", p.time_outside_capacity},
                    {"harvest", p.harvest},
                    {"in_class", p.in_class}});
  return {{"plants", robust.plants},
          {"in_class", robust.in_class},
          {"worst_final_error", robust.worst_final_error},
          {"worst_final_at", robust.worst_final_at},
          {"worst_settling_time",
           robust.worst_settling_time ? Json(*robust.worst_settling_time) : Json(nullptr)},
          {"never_settled", robust.never_settled},
          {"worst_time_outside_capacity", robust.worst_time_outside_capacity},
          {"harvest", {robust.harvest_lo, robust.harvest_hi}},
          {"band", {{"t", robust.t}, {"y_min", robust.y_min}, {"y_max", robust.y_max}}},
          {"message", robust.message},
          {"each", each}};
}

Json certify_output_json(const ScenarioCertificate& result, const std::string& source, bool series,
                         const RobustCertificate* robust) {
  Json json;
  json["certificate"] = certificate_to_json(result.certificate);
  json["scenario"] = source;
  json["validity"] = validity_to_json(result.validity);
  json["warnings"] = result.warnings;
  if (result.lyapunov) json["lyapunov_check"] = lyapunov_check_to_json(*result.lyapunov, series);
  if (robust) json["robust"] = robust_certificate_json(*robust);
  return json;
}

Json tuning_output_json(const TuningResult& result, const std::string& source) {
  Json json;
  json["tuning"] = tuning_to_json(result);
  json["controller"] = controller_to_json(result.tuned_controller);
  json["scenario"] = source;
  return json;
}

}  // namespace yieldtrack::io
