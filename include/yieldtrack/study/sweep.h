// run_sweep: every case of a SweepSpec, on `threads` threads of this process
// (and, when built with MPI and started under mpirun, on every rank), with
// the journal, the outputs and a callback per finished case.
//
//   study::SweepSpec spec = study::load_sweep_file("gains.json");
//   study::SweepOptions options;
//   options.out_dir = "gains";
//   options.threads = 2;
//   options.on_case = [](const study::CaseResult& c) { ... };  // streamed results
//   study::SweepSummary summary = study::run_sweep(spec, options);
//
// Cases are handed out one at a time (dynamic load balancing: cases differ
// in cost); each case's values depend only on the spec and its index, and
// the outputs are written in case order, so the files are identical for any
// number of threads or ranks. Finished cases are committed to the journal
// as they arrive; with `resume` only the cases missing from it run.
//
// Thread safety: run_sweep may be called from any thread; `on_case` and
// `progress` are called on the calling thread only, one call at a time.
#pragma once

#include <filesystem>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <yieldtrack/study/case_runner.h>
#include <yieldtrack/study/sweep_spec.h>

namespace yieldtrack::study {

struct SweepProgress {
  long done = 0, total = 0;  // finished cases (resumed ones included) of all
  double seconds = 0;        // since the start of this run
  double eta_seconds = -1;   // estimated time left; -1 while unknown
};

struct SweepOptions {
  std::filesystem::path out_dir;
  int threads = 1;
  bool resume = false;
  bool figures = true;  // summary figures (SVG) beside summary.md
  std::function<void(const CaseResult&)> on_case;
  std::function<void(const SweepProgress&)> progress;
};

struct SweepSummary {
  long cases = 0, run = 0, resumed = 0;  // all, run now, taken from the journal
  std::map<std::string, long> by_status;
  double seconds = 0;
  int ranks = 1;
  std::size_t plants_built = 0;            // distinct precomputed plants (this process)
  std::optional<long> certified_over_box;  // a base with a box: cases certified on all its plants
  std::vector<std::string> files;
  bool writer = true;  // false on MPI ranks other than 0 (they write nothing)
};

// InputError naming the field ("threads", "out_dir") for options no sweep can
// run with: threads in [1, 1024], out_dir not a file.
void validate(const SweepOptions& options);
// validate(options), and out_dir not the folder of the sweep's inputs
// (`inputs_dir`, where the sweep file or dict lives, or spec.base_dir, the
// base's folder: the outputs would replace its files). run_sweep calls it;
// front ends call it first to name their options.
void validate(const SweepOptions& options, const SweepSpec& spec,
              const std::filesystem::path& inputs_dir = {});

// The sweep's identity in the journal: its canonical JSON.
std::string sweep_identity(const SweepSpec& spec);

SweepSummary run_sweep(const SweepSpec& spec, const SweepOptions& options);

}  // namespace yieldtrack::study
