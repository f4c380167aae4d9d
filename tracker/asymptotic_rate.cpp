#include <algorithm>
#include <cmath>

#include <yieldtrack/model/errors.h>
#include <yieldtrack/model/number_text.h>
#include <yieldtrack/tracker/asymptotic_rate.h>

namespace yieldtrack {

Eigen::Matrix3d error_loop_matrix(const ControllerGains& g) {
  Eigen::Matrix3d m;
  m << -g.gamma, 0, -1, g.l1 - g.gamma, -g.l1, 0, g.l2, -g.l2, 0;
  return m;
}

Eigen::Matrix3d sampled_error_loop_matrix(const ControllerGains& g, double period) {
  // e' = -(gamma e_k + w_k) over the period; z_{k+1} = Phi z_k + Gamma u_k with
  // u_k = [(l1 - gamma) e_k - z2_k, l2 e_k]; the D* parts of z2 cancel.
  DiscreteObserver observer = discretise_observer(g, period);
  Eigen::Matrix<double, 2, 3> input;  // u_k as a function of (e, z1, w)
  input << g.l1 - g.gamma, 0, -1, g.l2, 0, 0;
  Eigen::Matrix<double, 2, 3> state;  // (z1, w) as a function of (e, z1, w)
  state << 0, 1, 0, 0, 0, 1;
  Eigen::Matrix3d md;
  md.row(0) << 1 - g.gamma * period, 0, -period;
  md.bottomRows<2>() = observer.phi * state + observer.gamma * input;
  return md;
}

double controller_rate(const ControllerGains& gains, double sample_period) {
  if (sample_period > 0) {
    double rho =
        sampled_error_loop_matrix(gains, sample_period).eigenvalues().cwiseAbs().maxCoeff();
    return -std::log(rho) / sample_period;
  }
  return -error_loop_matrix(gains).eigenvalues().real().maxCoeff();
}

std::optional<double> spectral_gap(const Spectrum& spectrum) {
  std::optional<double> gap;
  for (const auto& s : spectrum.roots) {
    if (std::abs(s) < 1e-8) continue;  // the simple root s = 0
    gap = std::min(gap.value_or(HUGE_VAL), -s.real());
  }
  return gap;
}

AsymptoticRate asymptotic_rate(const Spectrum& spectrum, const ControllerGains& gains,
                               double sample_period) {
  AsymptoticRate r;
  r.sample_period = sample_period;
  r.spectral_gap = spectral_gap(spectrum);
  r.controller_rate = controller_rate(gains, sample_period);
  r.stable = r.controller_rate > 0;
  bool population = r.spectral_gap && *r.spectral_gap < r.controller_rate;
  r.value = population ? *r.spectral_gap : r.controller_rate;
  r.limited_by = population ? "population" : "controller";
  r.note = "rate of e = ln(y/y_ref) once D stays inside its bounds";
  if (!r.spectral_gap) {
    r.note +=
        "; no non-zero characteristic root found in the spectrum box, so |Re s1| is "
        "unknown (the population may be slower)";
  }
  if (sample_period > 0) r.note += "; sampled data: the exact loop over one period";
  if (!r.stable) r.note += "; the unsaturated loop is unstable: the error does not decay";
  return r;
}

std::string asymptotic_rate_summary(const AsymptoticRate& r) {
  std::string gap = r.spectral_gap ? significant(*r.spectral_gap, 4) : std::string("unknown");
  std::string controller = r.sample_period > 0 ? "-ln rho(Md)/T" : "-alpha(M)";
  return "sharp asymptotic rate r = " + significant(r.value, 4) + " (limited by the " +
         r.limited_by + ": " + controller + " = " + significant(r.controller_rate, 4) +
         ", |Re s1| = " + gap + ")";
}

ControllerGains place_gains(double rate, std::optional<double> gap, const std::string& field) {
  if (!(rate > 0) || !std::isfinite(rate)) {
    throw InputError(field, format_number(rate), "must be a positive rate");
  }
  if (gap && !(rate < *gap)) {
    throw InputError(
        field, format_number(rate),
        "must be below the population's spectral gap |Re s1| = " + significant(*gap, 6) +
            ": no gains make the error decay faster than the population's own modes");
  }
  return {rate, 2 * rate, 2 * rate * rate};
}

}  // namespace yieldtrack
