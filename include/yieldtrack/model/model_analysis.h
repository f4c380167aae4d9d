// The analysis of a model (`yieldtrack analyze-model`, Python `analyze`):
// D* (LotkaSharpe), the mean age of k~, the spectrum 1 = int k~(a) e^{-s a} da
// in a box, the assumption checks A1, A2, B1, B3 and, for an initial profile
// x0 (optionally made compatible first), A3 and Pi(x0) (def_Pi).
// A failed A1, A2 or B1 is an InputError; a failed B3 or A3 is reported.
// Thread-safety: a ModelAnalysis is a value; analyze_model only reads its inputs.
#pragma once

#include <optional>
#include <string>

#include <yieldtrack/model/age_function.h>
#include <yieldtrack/model/age_model.h>
#include <yieldtrack/model/assumptions.h>
#include <yieldtrack/model/initial_profile.h>
#include <yieldtrack/model/spectrum.h>

namespace yieldtrack {

struct ModelAnalysisOptions {
  SpectrumOptions spectrum;                    // the box searched for roots
  std::optional<AgeFunction> initial_profile;  // x0, checked against A3 when given
  bool make_compatible = false;                // replace x0 by make_compatible(x0)
  std::string source;                          // names the model in InputErrors
};

struct ModelAnalysis {
  AssumptionCheck a1, a2, b1;
  B3Check b3;
  double dilution = 0;  // D*, (LotkaSharpe)
  double mean_age = 0;  // int a k~(a) da
  Spectrum spectrum;
  SpectrumBox box;                             // the box searched (the defaults resolved)
  std::optional<AgeFunction> initial_profile;  // x0 after the optional projection
  std::optional<A3Check> a3;
  double projection = 0;  // Pi(x0), (def_Pi), when x0 is given
};

ModelAnalysis analyze_model(const AgeModel& model, const ModelAnalysisOptions& options = {});

}  // namespace yieldtrack
