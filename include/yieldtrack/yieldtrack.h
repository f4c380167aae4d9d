// yieldtrack: the whole public C++ API in one include.
//
//   #include <yieldtrack/yieldtrack.h>
//   target_link_libraries(app PRIVATE yieldtrack::yieldtrack)   # find_package(yieldtrack)
//
// Each header below can also be included on its own, always spelled
// <yieldtrack/<folder>/name.h>. The usual flow (examples/library/main.cpp):
//   using namespace yieldtrack;
//   AgeModel model = io::load_model_file("model.json");          // io/model_json.h
//   Equilibrium eq = Equilibrium::compute(model);                 // D*, x*, k~ (LotkaSharpe)
//   Scenario scenario = io::load_scenario_file("scenario.json");  // io/scenario_json.h
//   VerificationResult r = verify_tracking(scenario);             // tracker/verification.h
//   ScenarioCertificate c = certify_scenario(scenario);           // L(y_ref), (def_L(yref))
// Errors: InputError (names the JSON path, value and rule) and NumericalError
// (<yieldtrack/model/errors.h>). The docs tests compile this example.
//
// Thread safety: each header states the thread-safety of its types; in short, values and models are
// immutable and shareable, Ipopt solves and PLplot drawing are serialised behind library-wide
// locks.
#pragma once

#include <yieldtrack/expr/expression.h>
#include <yieldtrack/expr/interval.h>
#include <yieldtrack/expr/parser.h>
#include <yieldtrack/identify/experiment_design.h>
#include <yieldtrack/identify/fit.h>
#include <yieldtrack/identify/fit_spec.h>
#include <yieldtrack/identify/free_output_model.h>
#include <yieldtrack/identify/reactor_log.h>
#include <yieldtrack/identify/sensitivity.h>
#include <yieldtrack/io/analysis_json.h>
#include <yieldtrack/io/certificate_json.h>
#include <yieldtrack/io/command_json.h>
#include <yieldtrack/io/csv_cells.h>
#include <yieldtrack/io/design_json.h>
#include <yieldtrack/io/fit_json.h>
#include <yieldtrack/io/input_files.h>
#include <yieldtrack/io/json_text.h>
#include <yieldtrack/io/json_util.h>
#include <yieldtrack/io/loop_json.h>
#include <yieldtrack/io/model_json.h>
#include <yieldtrack/io/pipeline_json.h>
#include <yieldtrack/io/plan_json.h>
#include <yieldtrack/io/reactor_log_csv.h>
#include <yieldtrack/io/reference_json.h>
#include <yieldtrack/io/resource_estimate.h>
#include <yieldtrack/io/result_json.h>
#include <yieldtrack/io/scenario_blocks.h>
#include <yieldtrack/io/scenario_json.h>
#include <yieldtrack/io/table_reference.h>
#include <yieldtrack/model/age_function.h>
#include <yieldtrack/model/age_model.h>
#include <yieldtrack/model/assumptions.h>
#include <yieldtrack/model/b3_enclosure.h>
#include <yieldtrack/model/bspline_basis.h>
#include <yieldtrack/model/bspline_reference.h>
#include <yieldtrack/model/chebyshev_function.h>
#include <yieldtrack/model/effective_support.h>
#include <yieldtrack/model/equilibrium.h>
#include <yieldtrack/model/equilibrium_enclosure.h>
#include <yieldtrack/model/errors.h>
#include <yieldtrack/model/formula_reference.h>
#include <yieldtrack/model/function_bounds.h>
#include <yieldtrack/model/initial_profile.h>
#include <yieldtrack/model/log_derivative_bounds.h>
#include <yieldtrack/model/log_derivative_enclosure.h>
#include <yieldtrack/model/model_analysis.h>
#include <yieldtrack/model/number_text.h>
#include <yieldtrack/model/quadrature.h>
#include <yieldtrack/model/reference.h>
#include <yieldtrack/model/references.h>
#include <yieldtrack/model/sampled_reference.h>
#include <yieldtrack/model/spectrum.h>
#include <yieldtrack/model/table_reference.h>
#include <yieldtrack/model/uncertainty.h>
#include <yieldtrack/model/units.h>
#include <yieldtrack/model/validity.h>
#include <yieldtrack/planner/nlp_problem.h>
#include <yieldtrack/planner/plan_problem.h>
#include <yieldtrack/planner/planner.h>
#include <yieldtrack/report/csv.h>
#include <yieldtrack/report/fit_figures.h>
#include <yieldtrack/report/plot.h>
#include <yieldtrack/report/summary.h>
#include <yieldtrack/report/tracking_figures.h>
#include <yieldtrack/report/verification_figures.h>
#include <yieldtrack/study/case_runner.h>
#include <yieldtrack/study/design.h>
#include <yieldtrack/study/distribution.h>
#include <yieldtrack/study/journal.h>
#include <yieldtrack/study/json_path.h>
#include <yieldtrack/study/plant_cache.h>
#include <yieldtrack/study/sweep.h>
#include <yieldtrack/study/sweep_figures.h>
#include <yieldtrack/study/sweep_outputs.h>
#include <yieldtrack/study/sweep_spec.h>
#include <yieldtrack/tracker/actuator.h>
#include <yieldtrack/tracker/asymptotic_rate.h>
#include <yieldtrack/tracker/certificate.h>
#include <yieldtrack/tracker/certificate_coverage.h>
#include <yieldtrack/tracker/certificate_scenario.h>
#include <yieldtrack/tracker/characteristics_plant.h>
#include <yieldtrack/tracker/closed_loop.h>
#include <yieldtrack/tracker/controller.h>
#include <yieldtrack/tracker/decay_fit.h>
#include <yieldtrack/tracker/galerkin_bias.h>
#include <yieldtrack/tracker/galerkin_plant.h>
#include <yieldtrack/tracker/lyapunov_check.h>
#include <yieldtrack/tracker/measurement.h>
#include <yieldtrack/tracker/metrics.h>
#include <yieldtrack/tracker/observer_certificate.h>
#include <yieldtrack/tracker/open_loop.h>
#include <yieldtrack/tracker/plant.h>
#include <yieldtrack/tracker/production.h>
#include <yieldtrack/tracker/scenario.h>
#include <yieldtrack/tracker/scenario_analysis.h>
#include <yieldtrack/tracker/tuning.h>
#include <yieldtrack/tracker/upwind_plant.h>
#include <yieldtrack/tracker/verification.h>
#include <yieldtrack/workflow/pipeline.h>
