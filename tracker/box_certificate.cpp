// The rate proven over an uncertainty box (tracker/box_certificate.h).
#include <algorithm>
#include <cmath>
#include <deque>

#include <yieldtrack/model/assumptions.h>
#include <yieldtrack/model/b3_enclosure.h>
#include <yieldtrack/model/equilibrium_enclosure.h>
#include <yieldtrack/model/errors.h>
#include <yieldtrack/model/validity.h>
#include <yieldtrack/tracker/box_certificate.h>

namespace yieldtrack {

namespace {

BoxRateProof not_proven(BoxRateProof p, const std::string& why) {
  p.proven = false;
  p.rate = 0;
  p.message = "not proven for the box: " + why;
  return p;
}

std::string range_text(const Interval& d) {
  return "[" + format_number(d.lo) + ", " + format_number(d.hi) + "]";
}

// The certificate's data for the whole box: D* at the end of its range where
// mu1 is least (worst_end), and the given sigma_max.
CertificateModel box_model(const Scenario& s, double dilution, double sigma_max) {
  CertificateModel m;
  m.dilution_min = s.model.dilution_min, m.dilution_max = s.model.dilution_max;
  m.equilibrium_dilution = dilution;
  m.age_max = m.written_age_max = s.simulated_model().written_age_max();
  m.a1 = m.a2 = m.b1 = m.b3 = true;  // A1, B1 proven over the box; A2 of the bounds
  m.sigma_max = sigma_max;
  return m;
}

// The end of [lo, hi] where mu1 is least (mu1 is concave in D*).
double worst_end(const Scenario& s, const CertificateReference& r, const Interval& d) {
  const auto mu1 = [&](double x) {
    return reference_rate(s.controller.gains.gamma, x, s.model.dilution_min, s.model.dilution_max,
                          r.sup_ratio, r.inf_ratio);
  };
  return mu1(d.lo) <= mu1(d.hi) ? d.lo : d.hi;
}

// Splits `box` along the constant widest relative to the whole box.
std::pair<Uncertainty, Uncertainty> split(const Uncertainty& box, const Uncertainty& whole) {
  std::string widest;
  double share = -1;
  for (const auto& [name, range] : box.constants) {
    const UncertainInterval& all = whole.constants.at(name);
    const double w = all.hi > all.lo ? (range.hi - range.lo) / (all.hi - all.lo) : 0;
    if (w > share) share = w, widest = name;
  }
  Uncertainty left = box, right = box;
  const UncertainInterval& r = box.constants.at(widest);
  left.constants[widest].hi = right.constants[widest].lo = 0.5 * (r.lo + r.hi);
  return {left, right};
}

// I(theta; sigma, lambda_B) < 1 for every plant, by branch and bound; the
// sub-boxes used are added to `boxes`. Empty string: proven; else why not.
std::string prove_b3(const AgeModel& plant, const Equilibrium& nominal, const Uncertainty& whole,
                     double sigma, int age_cells, int max_boxes, int max_cells, int& boxes) {
  std::deque<Uncertainty> open{whole};
  B3EnclosureOptions cells;
  cells.max_cells = max_cells;
  while (!open.empty()) {
    if (boxes >= max_boxes)
      return "the weighted B3 inequality at sigma = " + format_number(sigma) +
             " was not proven within " + std::to_string(max_boxes) +
             " sub-boxes (max_boxes); left open: " + box_text(open.front());
    const Uncertainty box = open.front();
    open.pop_front();
    ++boxes;
    const std::optional<Interval> dilution = enclose_equilibrium_on(plant, box, age_cells);
    if (dilution) {
      const Equilibrium centre = Equilibrium::compute(model_at(plant, box_centre(box)));
      const B3Minimum best = minimise_b3(centre, sigma);
      if (!(best.value < 1))
        return "the weighted B3 integral at sigma = " + format_number(sigma) + " is " +
               format_number(best.value) + " >= 1 at the plant " +
               plant_text(whole, box_centre(box));
      cells.width = 0.5 * (1 - best.value);
      const B3Enclosure e =
          enclose_b3_integral(nominal, box_intervals(box), *dilution, sigma, best.lambda, cells);
      if (e.proven && e.integral.hi < 1) continue;
    }
    const auto [left, right] = split(box, whole);
    open.push_back(left), open.push_back(right);
  }
  return "";
}

}  // namespace

BoxRateProof prove_rate_over_box(const Scenario& s, const Uncertainty& u,
                                 const std::vector<double>& sampled_sigma_max, bool sampled_valid,
                                 const CertificateOptions& options, const BoxProofOptions& proof) {
  BoxRateProof p;
  if (!sampled_valid) return not_proven(p, "not every sampled plant is certified");
  if (!s.reference) throw InputError("reference", "", "is required");
  const AgeModel plant = s.simulated_model();
  const Equilibrium nominal = Equilibrium::compute(plant);
  if (nominal.model().age_max != plant.written_age_max())
    return not_proven(p, "the model is computed on its effective support [0, " +
                             format_number(nominal.model().age_max) +
                             "], shorter than its age axis; the box proof needs the whole axis");
  const EquilibriumEnclosure e = enclose_equilibrium(plant, u);
  p.equilibrium_dilution = {e.lo, e.hi, true};
  const ValidityReport validity =
      check_validity(*s.reference, e.lo, s.model.dilution_min, s.model.dilution_max);
  if (!validity.proven)
    return not_proven(p, "class Y of the reference is not proven: " + validity.reason);
  CertificateReference reference = certificate_reference(validity);
  const double lower = e.lo - s.model.dilution_min - reference.sup_ratio;
  const double upper = s.model.dilution_max - e.hi + reference.inf_ratio;
  reference.in_class = lower > 0 && upper > 0;
  if (!reference.in_class)
    return not_proven(p, "the reference leaves class Y for some D* in " +
                             range_text(p.equilibrium_dilution) + " (margins " +
                             format_number(lower) + ", " + format_number(upper) + ")");
  p.sigma_max_sampled = *std::min_element(sampled_sigma_max.begin(), sampled_sigma_max.end());
  std::string why;
  for (double cap : {1.0, 0.9, 0.75, 0.5}) {
    const CertificateModel model =
        box_model(s, worst_end(s, reference, p.equilibrium_dilution), cap * p.sigma_max_sampled);
    const Certificate c = compute_certificate(model, reference, s.controller.gains, options);
    if (!c.valid) return not_proven(p, c.reasons.front());
    p.sigma = c.parameters.sigma, p.M = c.parameters.M, p.alpha1 = c.parameters.alpha1;
    why = prove_b3(plant, nominal, u, p.sigma, e.age_cells, proof.max_boxes, proof.max_cells,
                   p.sub_boxes);
    if (why.empty()) {
      p.proven = true;
      p.rate = c.rate;
      p.message = "proven for the box: L >= " + format_number(p.rate) + " for every plant (D* in " +
                  range_text(p.equilibrium_dilution) +
                  " proven; sigma = " + format_number(p.sigma) +
                  ", the weighted B3 inequality proven on " + std::to_string(p.sub_boxes) +
                  (p.sub_boxes == 1 ? " sub-box)" : " sub-boxes)");
      return p;
    }
    if (options.sigma || p.sub_boxes >= proof.max_boxes) break;
  }
  return not_proven(p, why);
}

}  // namespace yieldtrack
