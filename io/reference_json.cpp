#include <cmath>

#include <yieldtrack/io/reference_json.h>
#include <yieldtrack/io/uncertainty_json.h>
#include <yieldtrack/model/bspline_reference.h>
#include <yieldtrack/planner/robust_plan.h>

namespace yieldtrack::io {
namespace {

Json optional_number(const std::optional<double>& value) {
  return value ? Json(*value) : Json(nullptr);
}

// Relative agreement of two knot vectors.
bool same_knots(const Eigen::VectorXd& a, const std::vector<double>& b, double scale) {
  if (a.size() != static_cast<Eigen::Index>(b.size())) return false;
  for (std::size_t i = 0; i < b.size(); ++i)
    if (std::abs(a[i] - b[i]) > 1e-9 * scale) return false;
  return true;
}

}  // namespace

std::shared_ptr<const BsplineLogReference> parse_bspline_log_reference(const Json& json,
                                                                       const std::string& path) {
  ObjectReader r(json, path);
  const std::string type = r.required_string("type");
  if (type != "bspline_log")
    throw InputError(r.child_path("type"), "\"" + type + "\"", "must be \"bspline_log\"");
  const int k = r.optional_int("degree", 3);
  if (k < 2 || k > 9)
    throw InputError(r.child_path("degree"), std::to_string(k),
                     "must be in [2, 9] (the class Y needs y_ref in C1; a degree-1 spline in ln y "
                     "has a derivative that jumps at every knot)");
  const std::vector<double> knots = r.required_numbers("knots");
  const std::vector<double> coefficients = r.required_numbers("coefficients");
  const std::vector<double> domain = r.required_numbers("domain");
  const bool periodic = r.optional_bool("periodic", false);
  const std::string after = r.optional_string("after_domain", periodic ? "repeat" : "hold");
  r.optional("samples");  // informative: recomputed from the spline
  r.optional("report");
  r.finish();
  if (after != (periodic ? "repeat" : "hold"))
    throw InputError(r.child_path("after_domain"), "\"" + after + "\"",
                     periodic ? "must be \"repeat\" for a periodic spline"
                              : "must be \"hold\" for a clamped spline");
  if (domain.size() != 2 || domain[0] != 0.0 || !(domain[1] > 0.0))
    throw InputError(r.child_path("domain"), brief(json.at("domain")), "must be [0, T] with T > 0");
  const int intervals = static_cast<int>(knots.size()) - 2 * k - 1;
  if (intervals < 1)
    throw InputError(r.child_path("knots"), std::to_string(knots.size()) + " values",
                     "a degree-" + std::to_string(k) + " spline needs at least " +
                         std::to_string(2 * k + 2) + " knots");
  const double T = domain[1];
  BsplineBasis basis =
      periodic ? BsplineBasis::periodic(k, intervals, T) : BsplineBasis::clamped(k, intervals, T);
  if (!same_knots(basis.knots(), knots, T))
    throw InputError(r.child_path("knots"), "",
                     std::string("must be the uniform ") +
                         (periodic ? "periodic knots (j - k) T / n, j = 0..n + 2k"
                                   : "clamped knots (ends repeated degree + 1 times)") +
                         " on the domain [0, " + format_number(T) + "] (as plan-reference writes)");
  if (static_cast<int>(coefficients.size()) != basis.num_basis())
    throw InputError(r.child_path("coefficients"), std::to_string(coefficients.size()) + " values",
                     "must have len(knots) - degree - 1 = " + std::to_string(basis.num_basis()));
  Eigen::VectorXd p(basis.num_parameters());
  for (int i = 0; i < p.size(); ++i) p[i] = coefficients[i];
  for (int j = 0; periodic && j < k; ++j)
    if (std::abs(coefficients[intervals + j] - coefficients[j]) >
        1e-12 * (1 + std::abs(coefficients[j])))
      throw InputError(r.child_path("coefficients") + "[" + std::to_string(intervals + j) + "]",
                       format_number(coefficients[intervals + j]),
                       "must repeat coefficients[" + std::to_string(j) +
                           "] (periodic: the last degree coefficients repeat the first)");
  try {
    return std::make_shared<BsplineLogReference>(std::move(basis), std::move(p));
  } catch (const InputError& e) {
    throw e.within(path);
  }
}

ReferencePtr parse_bspline_reference(const Json& json, const std::string& path) {
  return parse_bspline_log_reference(json, path);
}

ReferencePtr load_reference_file(const std::filesystem::path& file) {
  const Json json = read_json_file(file);
  try {
    return parse_bspline_log_reference(json, "");
  } catch (const InputError& e) {
    throw InputError(file.string() + (e.field().empty() ? "" : ": " + e.field()), e.value(),
                     e.rule());
  }
}

void check_reference_samples(int samples) {
  if (samples < 2) throw InputError("samples", std::to_string(samples), "must be >= 2");
}

Json reference_to_json(const PlannedReference& planned, int samples) {
  planned.summary.require_usable();
  if (!planned.reference) throw NumericalError("reference_to_json: no reference in the plan");
  check_reference_samples(samples);
  const BsplineLogReference& ref = *planned.reference;
  const BsplineBasis& basis = ref.basis();
  const double T = basis.domain_end();
  const Eigen::VectorXd c = ref.de_boor_coefficients();
  Json t = Json::array(), y = Json::array(), ydot = Json::array(), dilution = Json::array();
  for (int i = 0; i < samples; ++i) {
    const double time = i + 1 == samples ? T : T * i / (samples - 1);
    // y' = v' e^v (bspline_reference.h): one evaluation of v and one of v' per sample.
    const double value = ref.value(time), log_derivative = ref.log_derivative(time);
    t.push_back(time), y.push_back(value), ydot.push_back(log_derivative * value);
    dilution.push_back(planned.dilution - log_derivative);
  }
  const PlanSummary& s = planned.summary;
  Json json = Json::object();
  json["type"] = "bspline_log";
  json["degree"] = basis.degree();
  json["knots"] =
      std::vector<double>(basis.knots().data(), basis.knots().data() + basis.knots().size());
  json["coefficients"] = std::vector<double>(c.data(), c.data() + c.size());
  json["domain"] = {0.0, T};
  json["periodic"] = basis.is_periodic();
  json["after_domain"] = basis.is_periodic() ? "repeat" : "hold";
  json["samples"] = {{"t", t}, {"y", y}, {"ydot", ydot}, {"dilution", dilution}};
  json["report"] = {
      {"objective", s.objective},
      {"objective_steady_state", optional_number(s.objective_steady_state)},
      {"margin", s.margin},
      {"sup_ratio", s.sup_ratio},
      {"inf_ratio", s.inf_ratio},
      {"ipopt", {{"status", s.status}, {"iterations", s.iterations}, {"seconds", s.seconds}}}};
  if (planned.uncertainty && planned.enclosure) {
    json["report"]["uncertainty"] = uncertainty_json(*planned.uncertainty);
    json["report"]["equilibrium_interval"] = {planned.enclosure->lo, planned.enclosure->hi};
    json["report"]["robust"] = robust_plan_line(planned);
  }
  return json;
}

void write_reference_file(const std::filesystem::path& file, const PlannedReference& planned,
                          int samples) {
  write_json_atomically(file, reference_to_json(planned, samples));
}

}  // namespace yieldtrack::io
