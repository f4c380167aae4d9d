#include <yieldtrack/io/analysis_json.h>

namespace yieldtrack::io {
namespace {

Json check_json(const AssumptionCheck& check) {
  return {{"ok", check.ok}, {"proven", check.proven}, {"message", check.message}};
}

Json assumptions_json(const ModelAnalysis& r) {
  Json assumptions = {{"A1", check_json(r.a1)}, {"A2", check_json(r.a2)}, {"B1", check_json(r.b1)}};
  assumptions["B3"] = {{"ok", r.b3.ok},
                       {"message", r.b3.message},
                       {"lambda", r.b3.lambda},
                       {"value", r.b3.value},
                       {"sigma_max", r.b3.sigma_max},
                       {"lambda_at_sigma_max", r.b3.lambda_at_sigma_max}};
  if (r.a3) {
    assumptions["A3"] = {{"ok", r.a3->ok},
                         {"proven", r.a3->proven},
                         {"message", r.a3->message},
                         {"minimum", r.a3->minimum},
                         {"argmin", r.a3->argmin},
                         {"boundary_value", r.a3->boundary_value},
                         {"birth_integral", r.a3->birth_integral},
                         {"output", r.a3->output}};
  }
  return assumptions;
}

}  // namespace

Json analysis_to_json(const ModelAnalysis& r, const AgeModel& model, const std::string& source) {
  Json report;
  report["model"] = source;
  report["equilibrium_dilution"] = r.dilution;
  report["age_max"] = model.written_age_max();
  report["effective_age_max"] = model.age_max;
  report["effective_support"] = {{"truncated", model.support.truncated},
                                 {"proven", model.support.proven},
                                 {"message", model.support.summary()}};
  if (model.calibration) {
    const std::string& name = model.calibration->constant;
    report["calibrated_constants"] = {{name, model.constants.at(name)}};
  }
  Json roots = Json::array();
  for (const auto& s : r.spectrum.roots) roots.push_back({s.real(), s.imag()});
  report["spectrum"] = roots;
  report["spectrum_count"] = r.spectrum.counted;
  report["spectrum_complete"] = r.spectrum.complete;
  report["spectrum_box"] = {
      {"re_min", r.box.re_min}, {"re_max", r.box.re_max}, {"im_max", r.box.im_max}};
  if (r.initial_profile) {
    report["initial_profile"] = r.initial_profile->description();
    report["projection"] = r.projection;
  }
  report["assumptions"] = assumptions_json(r);
  return report;
}

}  // namespace yieldtrack::io
