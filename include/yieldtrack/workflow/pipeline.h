// The whole design loop in one call (`yieldtrack pipeline`):
//   1. plan a yield reference with Ipopt (planner/planner.h);
//   2. check it against the validity class Y (ValidYref; model/validity.h);
//   3. simulate the closed loop (D_FF)-(D_CL) on the Galerkin model (section 6,
//      lambda_dot) and on the exact plant (characteristics / delay model, IDE_psi);
//   4. certify it: L(y_ref) of Theorem 1 (def_L(yref)) and which term binds,
//      through certify_scenario on the exact plant's scenario (the first plant's without it);
//   5. with an uncertainty box (the plan's, or the pipeline's own block in its
//      place): the plan is planned over the box (planner/robust_plan.h), the
//      certified plant's scenario is certified on the box's plants
//      (certify_over_box) and each plant's scenario is run on them
//      (verify_over_box), the same sample of plants for both; a sample, not
//      a proof for the box, and the results say so;
//   6. write figures (report/tracking_figures.h) and summary.md / summary.json
//      (report/summary.h).
// A workflow: it calls the planner, the tracker, io and report, and is called by
// the commands and by the sweep (study/), which runs a pipeline per case.
// The JSON outputs (reference.json, result.json, certificate.json) are written
// by the caller through the io/ writers; run_pipeline returns the typed
// results and writes the SVG figures and the summary into options.out_dir.
//
// Thread safety: run_pipeline may run on many threads at once for distinct out_dirs: its Ipopt
// solve and its figure drawing hold the library's locks (planner/planner.h, report/plot.h);
// `progress` is called on the calling thread.
#pragma once

#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <yieldtrack/io/pipeline_json.h>
#include <yieldtrack/model/validity.h>
#include <yieldtrack/planner/planner.h>
#include <yieldtrack/report/summary.h>
#include <yieldtrack/tracker/certificate.h>
#include <yieldtrack/tracker/closed_loop.h>
#include <yieldtrack/tracker/metrics.h>
#include <yieldtrack/tracker/robust_certificate.h>
#include <yieldtrack/tracker/robust_verification.h>
#include <yieldtrack/tracker/verification.h>

namespace yieldtrack::workflow {

using report::SummaryInput;

using PipelineSpec = io::PipelineSpec;  // io/pipeline_json.h

struct PipelineOptions {
  std::filesystem::path out_dir;
  bool csv = false;  // also write tracking_<plant>.csv and reference.csv
  // Called with one line per step (the CLI prints them on stderr unless --quiet).
  std::function<void(const std::string&)> progress;
  BoxSampleOptions box;  // the plants of an uncertainty box: samples, seed, threads
};

// The pipeline on the plants of its uncertainty box.
struct PipelineBox {
  Uncertainty uncertainty;
  RobustCertificate certificate;         // certify_over_box on the certified plant's scenario
  std::vector<RobustVerification> runs;  // verify_over_box, one per plant, in spec order
  // robust_plan_line of the plan, then the certificate's message: "robust class Y proven
  // for the box ... (D* ∈ [...] proven); certified for n of N plants; worst L = ... at ...;
  // certified on N sampled plants, not proven for the box".
  std::string line;
};

struct PipelineResult {
  PlannedReference plan;
  ValidityReport validity;
  std::string initial_profile_note;               // A3 outcome (projected or not)
  std::vector<VerificationResult> verifications;  // one per plant, in spec order (run, metrics)
  std::vector<std::string> plant_warnings;        // e.g. the Galerkin spurious eigenvalue
  std::optional<std::vector<double>> galerkin_residual;  // r(t) on the Galerkin run's grid
  Certificate certificate;
  std::optional<PipelineBox> box;  // with an uncertainty box
  SummaryInput summary;            // what summary.md/json were written from
  std::vector<std::string> files;  // written by run_pipeline (figures, summary)
};

// The standing assumptions A1, A2, B1 and A3 are checked before anything is
// planned, and nothing is written until everything is computed.
// Throws InputError for bad specs (a plan the request makes infeasible names
// the nearest feasible one), NumericalError when Ipopt or a plant fails; a
// failed plan is never passed on as if it were good.
PipelineResult run_pipeline(const PipelineSpec& spec, const PipelineOptions& options);

// The verify-tracking scenario of one plant of a pipeline: the plan's model
// (also the simulated one), x0, the planned reference, controller and settings.
Scenario pipeline_scenario(const PipelineSpec& spec, ReferencePtr reference,
                           const std::string& plant);

}  // namespace yieldtrack::workflow
