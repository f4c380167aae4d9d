// yieldtrack: the public C++ API in one include.
//
//   #include <yieldtrack/yieldtrack.h>        // installed: <prefix>/include/yieldtrack/
//   target_link_libraries(app PRIVATE yieldtrack::yieldtrack)
//
// The folders' own headers are installed beside this one as
// <prefix>/include/yieldtrack/{model,tracker,planner,io,report}/*.h and are
// included as "model/equilibrium.h" etc. (the package puts
// <prefix>/include/yieldtrack on the include path). The usual flow, in a few
// calls (see examples/library/main.cpp and README.md):
//   AgeModel model = io::load_model_file("model.json");          // model/age_model.h
//   Equilibrium eq(model);  ...                                    // D*, x*, k~, pi (LotkaSharpe)
//   PlannedReference plan = plan_reference(request, D*, Dmin, Dmax); // planner/planner.h
//   ClosedLoopResult run = simulate_closed_loop(plant, *plan.reference, ...); //
//   tracker/closed_loop.h Certificate c = compute_certificate(eq, validity, gains);      //
//   tracker/certificate.h (def_L(yref))
// Errors: InputError (names the JSON path, value and rule) and NumericalError (model/errors.h).
#pragma once

#include "io/json_util.h"
#include "io/model_json.h"
#include "io/pipeline_json.h"
#include "io/plan_json.h"
#include "io/reference_json.h"
#include "model/age_function.h"
#include "model/age_model.h"
#include "model/assumptions.h"
#include "model/equilibrium.h"
#include "model/errors.h"
#include "model/initial_profile.h"
#include "model/reference.h"
#include "model/spectrum.h"
#include "model/validity.h"
#include "planner/planner.h"
#include "report/csv.h"
#include "report/pipeline.h"
#include "report/plot.h"
#include "report/summary.h"
#include "report/tracking_figures.h"
#include "report/verification_figures.h"
#include "tracker/certificate.h"
#include "tracker/characteristics_plant.h"
#include "tracker/closed_loop.h"
#include "tracker/controller.h"
#include "tracker/galerkin_plant.h"
#include "tracker/metrics.h"
#include "tracker/plant.h"
