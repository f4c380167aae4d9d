// The yieldtrack commands. Each lives in its own file cli/<command>.cpp and
// registers a CLI11 subcommand; the subcommand's callback stores the action
// to run in `action`. The CLI only parses, calls the library and prints.
// with_options false: the subcommand is registered with its name and
// description only (what `yieldtrack --help` lists); main() declares the
// options of the commands named on the command line alone, since declaring
// every command's options costs each start about 0.8 M instructions.
#pragma once

#include <CLI/CLI.hpp>
#include <functional>

namespace yieldtrack::cli {

using Action = std::function<int()>;  // returns the exit code

void add_analyze_model_command(CLI::App& app, Action& action, bool with_options);
void add_verify_tracking_command(CLI::App& app, Action& action, bool with_options);
void add_certify_command(CLI::App& app, Action& action, bool with_options);
void add_tune_command(CLI::App& app, Action& action, bool with_options);
void add_plan_reference_command(CLI::App& app, Action& action, bool with_options);
void add_pipeline_command(CLI::App& app, Action& action, bool with_options);
void add_sweep_command(CLI::App& app, Action& action, bool with_options);
void add_fit_command(CLI::App& app, Action& action, bool with_options);
void add_design_experiment_command(CLI::App& app, Action& action, bool with_options);

}  // namespace yieldtrack::cli
