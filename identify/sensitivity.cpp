// Difference sensitivities of ln <p, u[tau]> (identify/sensitivity.h).
#include <algorithm>
#include <cmath>

#include <yieldtrack/identify/sensitivity.h>

namespace yieldtrack {

double parameter_scale(const EstimatedConstant& e) {
  return e.initial != 0 ? std::abs(e.initial) : (e.upper - e.lower) / 2;
}

namespace {

// The points theta_j + offsets[k] h and weights w_k of one stencil:
// d/dtheta ~ sum_k w_k g(theta_j + offsets[k] h) / h.
struct Stencil {
  std::vector<double> offsets, weights;
  double h = 0;
};

Stencil central_stencil(DifferenceScheme scheme, double h) {
  if (scheme == DifferenceScheme::kCentral) return {{-1, 1}, {-0.5, 0.5}, h};
  return {{-2, -1, 1, 2}, {1.0 / 12, -8.0 / 12, 8.0 / 12, -1.0 / 12}, h};
}

// One-sided, same order, towards `side` (+1 or -1); offset 0 is the centre.
Stencil one_sided_stencil(DifferenceScheme scheme, double h, double side) {
  Stencil s;
  s.h = h;
  if (scheme == DifferenceScheme::kCentral) {
    s.offsets = {0, side, 2 * side};
    s.weights = {-1.5 * side, 2 * side, -0.5 * side};
  } else {
    s.offsets = {0, side, 2 * side, 3 * side, 4 * side};
    for (double w : {-25.0, 48.0, -36.0, 16.0, -3.0}) s.weights.push_back(side * w / 12);
  }
  return s;
}

Stencil stencil_for(const EstimatedConstant& e, double value, DifferenceScheme scheme) {
  const double relative = scheme == DifferenceScheme::kCentral ? 1e-4 : 1e-2;
  const int reach = scheme == DifferenceScheme::kCentral ? 2 : 4;  // of a one-sided stencil
  double h = std::min(relative * parameter_scale(e), (e.upper - e.lower) / (2.0 * reach));
  const int central_reach = scheme == DifferenceScheme::kCentral ? 1 : 2;
  if (value - central_reach * h >= e.lower && value + central_reach * h <= e.upper)
    return central_stencil(scheme, h);
  return one_sided_stencil(scheme, h, value + reach * h <= e.upper ? 1.0 : -1.0);
}

struct Column {
  std::vector<Eigen::VectorXd> g;
  double dilution = 0;
};

void accumulate(Column& sum, const FreeOutputModel::Prediction& p, double weight,
                const std::vector<bool>& affected) {
  sum.dilution += weight * p.dilution;
  for (std::size_t e = 0; e < sum.g.size(); ++e)
    if (affected[e]) sum.g[e] += weight * p.log_output[e];
}

// The prediction at theta + offset h e_j: a model constant rebuilds the
// model, a profile name only the profiles it affects.
FreeOutputModel::Prediction shifted(const FreeOutputModel& model, const Eigen::VectorXd& theta,
                                    int j, double delta, const FreeOutputModel::Prediction& centre,
                                    const std::vector<bool>& affected,
                                    const std::shared_ptr<const Equilibrium>& base) {
  Eigen::VectorXd x = theta;
  x[j] += delta;
  FreeOutputModel::Prediction p;
  const std::shared_ptr<const Equilibrium> eq =
      model.is_model_constant(j) ? model.equilibrium(x) : base;
  p.dilution = eq->dilution();
  for (int e = 0; e < model.experiments(); ++e)
    p.log_output.push_back(affected[e] ? model.log_output(*eq, x, e) : centre.log_output[e]);
  return p;
}

}  // namespace

Sensitivities log_output_sensitivities(const FreeOutputModel& model, const Eigen::VectorXd& theta,
                                       DifferenceScheme scheme, const std::vector<bool>& free,
                                       const FreeOutputModel::Prediction* value) {
  Sensitivities s;
  s.value = value ? *value : model.evaluate(theta);
  const int p = model.parameters(), experiments = model.experiments();
  s.dilution_gradient = Eigen::RowVectorXd::Zero(p);
  for (int e = 0; e < experiments; ++e)
    s.jacobian.push_back(Eigen::MatrixXd::Zero(s.value.log_output[e].size(), p));
  std::shared_ptr<const Equilibrium> base;  // for profile-only names
  for (int j = 0; j < p; ++j) {
    if (!free.empty() && !free[j]) continue;
    std::vector<bool> affected(experiments);
    for (int e = 0; e < experiments; ++e) affected[e] = model.affects(j, e);
    if (!model.is_model_constant(j) && !base) base = model.equilibrium(theta);
    const Stencil st = stencil_for(model.spec().estimate[j], theta[j], scheme);
    Column sum;
    for (int e = 0; e < experiments; ++e)
      sum.g.push_back(Eigen::VectorXd::Zero(s.value.log_output[e].size()));
    for (std::size_t k = 0; k < st.offsets.size(); ++k) {
      const FreeOutputModel::Prediction at =
          st.offsets[k] == 0
              ? s.value
              : shifted(model, theta, j, st.offsets[k] * st.h, s.value, affected, base);
      accumulate(sum, at, st.weights[k], affected);
    }
    s.dilution_gradient[j] = model.is_model_constant(j) ? sum.dilution / st.h : 0.0;
    for (int e = 0; e < experiments; ++e)
      if (affected[e]) s.jacobian[e].col(j) = sum.g[e] / st.h;
  }
  return s;
}

}  // namespace yieldtrack
