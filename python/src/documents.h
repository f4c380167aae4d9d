// The input documents of the Python module: Model, Scenario, Plan, Pipeline, Sweep.
// Each is read from a dict (the JSON format's Python spelling) or a file
// through the io/ readers, so that there is one schema with two spellings;
// Python callables stand where a formula is accepted (mortality, birth_kernel,
// output_weight, initial_profile; a formula reference's y and derivative, a
// plan's weight and demand) and are sampled once, when the document is built
// (model/chebyshev_function.h, model/sampled_reference.h). A Sweep takes none.
// Thread-safety: a document is immutable after construction; its typed value
// may be read from several threads; `document` (a Python dict) needs the GIL.
#pragma once

#include <filesystem>
#include <memory>
#include <string>

#include "convert.h"
#include <yieldtrack/io/pipeline_json.h>
#include <yieldtrack/io/plan_json.h>
#include <yieldtrack/model/chebyshev_function.h>
#include <yieldtrack/study/sweep_spec.h>
#include <yieldtrack/tracker/scenario.h>
#include <yieldtrack/tracker/scenario_analysis.h>

namespace yieldtrack::python {

template <class Typed>
struct Document {
  Typed value;                     // what the io/ reader built (callables substituted)
  py::object document;             // a copy of the dict given (its callables shared)
  std::string source;              // the file it came from, or "<dict>"
  std::filesystem::path base_dir;  // resolves relative paths inside
};

using ModelDocument = Document<AgeModel>;
// A scenario carries its analysis across calls (D*, x0, the plant, the
// spectrum's rightmost roots, A1-A3, B3: tracker/scenario_analysis.h), one per
// plant name, built by the first simulate() that needs it; the document is
// immutable, so the analysis stays true for it.
struct ScenarioDocument : Document<Scenario> {
  ScenarioAnalyses analyses;
};
using PlanDocument = Document<io::PlanSpec>;
using PipelineDocument = Document<io::PipelineSpec>;
using SweepDocument = Document<study::SweepSpec>;

// A Python callable of a numpy array (numpy in, numpy out) as the library's sampler;
// the sampler calls Python: use it with the GIL held and do not keep it.
VectorisedSampler python_sampler(const py::object& function, const std::string& field);
// A Python callable of age (numpy in, numpy out) as a function on [0, age_max].
AgeFunction sample_callable(const py::object& function, double age_max, const std::string& field);

void register_documents(py::module_& m);

}  // namespace yieldtrack::python
