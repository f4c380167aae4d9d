// What a fit's data can and cannot tell (docs/fit.md, "What the data can tell"),
// from the model's structure and the fit's covariance:
//  - a constant that enters only mu, and there as an age-independent part
//    (d mu/d c the same at every age, k and p unchanged), acts exactly like
//    D: the data identify it only through D* (dD*/dc = -d mu/d c);
//  - under relative noise, ln y + int D = ln <p, u[t]> does not depend on the
//    dilution record: it carries no information about the population, the
//    transient does (sampling times, initial profile); under absolute noise
//    it only weights the samples;
//  - the transient decays like e^{Re s1 t}: samples later than 3/|Re s1|
//    mostly measure D*;
//  - |correlation| > 0.99 between two estimates: which combination the data
//    fix (through D* when D* stays constant along the other direction).
//
// Thread safety: pure functions; safe from any thread.
#pragma once

#include <Eigen/Dense>
#include <string>
#include <vector>

#include <yieldtrack/identify/fit.h>
#include <yieldtrack/identify/free_output_model.h>

namespace yieldtrack::identify_detail {

// The constants among the estimates that are age-independent parts of mu:
// d mu/d c (the same at every age), or 0 for the others.
std::vector<double> age_independent_mortality(const FreeOutputModel& model,
                                              const Eigen::VectorXd& theta);

std::vector<std::string> structure_notes(const FreeOutputModel& model, const Eigen::VectorXd& theta,
                                         NoiseModel noise,
                                         const std::vector<double>& mortality_shift,
                                         const Equilibrium& fitted);

// Warnings for |correlation| > 0.99: which combination is determined.
std::vector<std::string> correlation_warnings(const FitResult& result,
                                              const Eigen::RowVectorXd& dilution_gradient,
                                              const std::vector<double>& scale);

}  // namespace yieldtrack::identify_detail
