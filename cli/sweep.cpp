// yieldtrack sweep SWEEP.json --out-dir DIR [--threads N] [--resume] [--quiet]:
// run every case of a design study and write cases.csv, summary.json,
// summary.md and figures (MPI: under mpirun, rank 0 writes).
#include <malloc.h>

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <limits>
#include <string>

#include "cli/commands.h"
#include "cli/option_names.h"
#include <yieldtrack/io/input_files.h>
#include <yieldtrack/model/errors.h>
#include <yieldtrack/study/sweep.h>

namespace yieldtrack::cli {
namespace {

namespace fs = std::filesystem;

struct SweepArguments {
  std::string sweep_file;
  std::string out_dir;
  int threads = 1;
  bool resume = false;
  bool quiet = false;
  bool allow_many_cases = false;
  bool no_figures = false;
};

// The output folder must not hold the inputs (its files are replaced): the
// library's rules (study::validate), then no output over an input file.
void check_options(const SweepArguments& args, const study::SweepSpec& spec,
                   const study::SweepOptions& options) {
  validate_as_options(
      [&] { study::validate(options, spec, fs::absolute(args.sweep_file).parent_path()); });
  io::prepare_output_folder("--out-dir", args.out_dir);
  io::check_outputs({}, io::outputs_in("--out-dir", args.out_dir, {"cases.csv", "summary.json"}));
}

void print_progress(const study::SweepProgress& p) {
  std::fprintf(stderr, "\rsweep: %ld/%ld cases, %.1f s", p.done, p.total, p.seconds);
  if (p.eta_seconds >= 0) std::fprintf(stderr, ", about %.0f s left   ", p.eta_seconds);
  if (p.done == p.total) std::fprintf(stderr, "\n");
}

// This process's allocator (glibc, mallopt): every case frees its series
// (a few hundred kB) and the next one allocates them again; with the default
// trim threshold each free gave the pages back to the kernel (madvise, a TLB
// flush on every core the threads run on) and the next case faulted them in
// again, a third of a gain sweep's CPU time. Freed memory up to 64 MiB stays
// with the process, which ends with the sweep.
void keep_freed_memory() { mallopt(M_TRIM_THRESHOLD, 64 << 20); }

int run(const SweepArguments& args) {
  study::SweepOptions options;
  options.out_dir = args.out_dir;
  options.threads = args.threads;
  options.resume = args.resume;
  options.figures = !args.no_figures;
  if (!args.quiet) options.progress = print_progress;
  validate_as_options([&] { study::validate(options); });  // the options before the files
  const study::SweepSpec spec = study::load_sweep_file(
      args.sweep_file,
      args.allow_many_cases ? std::numeric_limits<long>::max() : study::kDefaultCaseLimit);
  check_options(args, spec, options);
  keep_freed_memory();
  const study::SweepSummary summary = study::run_sweep(spec, options);
  if (!summary.writer) return 0;
  std::cout << "sweep: " << summary.cases << " cases (" << summary.run << " run, "
            << summary.resumed << " from the journal) in " << summary.seconds << " s on "
            << args.threads << " thread(s) x " << summary.ranks << " rank(s); "
            << summary.plants_built << " plant(s) built\n";
  for (const auto& [status, count] : summary.by_status)
    std::cout << "  " << status << ": " << count << "\n";
  if (summary.certified_over_box)
    std::cout << "  certified on every sampled plant of the box in " << *summary.certified_over_box
              << " of " << summary.cases << " cases (a sample, not proven for the box)\n";
  std::cout << "summary: " << (fs::path(args.out_dir) / "summary.md").string() << "\n";
  return 0;
}

}  // namespace

void add_sweep_command(CLI::App& app, Action& action) {
  auto args = std::make_shared<SweepArguments>();
  auto* command = app.add_subcommand(
      "sweep",
      "Run a design study: every case of a grid, Monte Carlo or Latin hypercube design over\n"
      "parameters of a base scenario or pipeline, in parallel, with a SQLite journal\n"
      "(--resume continues an interrupted sweep). Writes cases.csv, summary.json,\n"
      "summary.md and SVG figures. Built with MPI, mpirun shares the cases among ranks.\n\n"
      "Example:\n  yieldtrack sweep examples/sweep/gains.json --out-dir out/gains --threads 2\n");
  command->add_option("SWEEP", args->sweep_file, "sweep JSON file")->required();
  command->add_option("--out-dir", args->out_dir, "output folder (created if missing)")->required();
  command->add_option("--threads", args->threads, "worker threads per process (default 1)");
  command->add_flag("--resume", args->resume, "continue the sweep journaled in --out-dir");
  command->add_flag("--quiet", args->quiet, "no progress on stderr");
  command->add_flag("--allow-many-cases", args->allow_many_cases, "allow more than 100000 cases");
  command->add_flag("--no-figures", args->no_figures, "write no SVG figures");
  command->callback([&action, args] { action = [args] { return run(*args); }; });
}

}  // namespace yieldtrack::cli
