// The standing assumptions of a claim, checked in one place (model/standing_assumptions.h).
#include <stdexcept>

#include <yieldtrack/model/errors.h>
#include <yieldtrack/model/number_text.h>
#include <yieldtrack/model/standing_assumptions.h>

namespace yieldtrack {
namespace {

ValidityReport reference_check(const AssumptionSubject& s, double dilution) {
  const double lower = dilution - s.dilution_max, upper = dilution - s.dilution_min;
  const ValidityReport* known = s.known_validity;
  if (known && known->limit_lower == lower && known->limit_upper == upper) return *known;
  return check_validity(*s.reference, dilution, s.dilution_min, s.dilution_max, s.validity);
}

void add_gap(std::vector<std::string>& gaps, const AssumptionCheck& check) {
  if (!check.ok || !check.proven) gaps.push_back(check.message);
}

std::string bounds_text(const StandingAssumptions& c) {
  return "[" + format_number(c.dilution_min) + ", " + format_number(c.dilution_max) + "]";
}

}  // namespace

std::vector<std::string> StandingAssumptions::gaps() const {
  std::vector<std::string> out;
  add_gap(out, a1);
  add_gap(out, a2);
  add_gap(out, b1);
  if (a3 && (!a3->ok || !a3->proven)) out.push_back(a3->message);
  if (b2 && !b2->in_class)
    out.push_back(b2->proven ? "B2 fails: " + b2->message : "B2 not proven: " + b2->reason);
  if (b3 && !b3->ok) out.push_back(b3->message);
  return out;
}

StandingAssumptions check_standing_assumptions(const AssumptionSubject& s) {
  if (!s.equilibrium) throw std::invalid_argument("check_standing_assumptions: no equilibrium");
  const Equilibrium& equilibrium = *s.equilibrium;
  StandingAssumptions c;
  c.dilution_min = s.dilution_min;
  c.dilution_max = s.dilution_max;
  if (s.model) {
    c.a2 = check_a2(s.dilution_min, s.dilution_max);
    c.a1 = check_a1(equilibrium.model());
    c.b1 = check_b1(s.dilution_min, s.dilution_max, equilibrium.dilution());
  }
  if (s.initial_profile) c.a3 = check_a3(equilibrium, *s.initial_profile);
  if (s.reference)
    c.b2 = reference_check(
        s, s.reference_dilution != 0 ? s.reference_dilution : equilibrium.dilution());
  if (s.b3) c.b3 = check_b3(equilibrium);
  return c;
}

void require_standing_assumptions(const StandingAssumptions& c, const AssumptionFields& fields,
                                  bool allow_invalid_reference) {
  if (!c.a2.ok) throw InputError(fields.bounds, bounds_text(c), c.a2.message);
  if (!c.a1.ok) throw InputError(fields.model, "", c.a1.message);
  if (!c.b1.ok) throw InputError(fields.bounds, bounds_text(c), c.b1.message);
  if (c.a3 && !c.a3->ok) throw InputError(fields.initial_profile, "", c.a3->message);
  if (c.b2 && !c.b2->in_class && c.b2->proven && !allow_invalid_reference)
    throw InputError(fields.reference, fields.reference_value,
                     "B2 fails, the reference is not in the class Y: " + c.b2->message +
                         " (set \"allow_invalid_reference\": true to run it anyway)");
}

}  // namespace yieldtrack
