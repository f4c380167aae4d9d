// The yieldtrack commands. Each lives in its own file cli/<command>.cpp and
// registers a CLI11 subcommand; the subcommand's callback stores the action
// to run in `action`. The CLI only parses, calls the library and prints.
#pragma once

#include <CLI/CLI.hpp>
#include <functional>

namespace yieldtrack::cli {

using Action = std::function<int()>;  // returns the exit code

void add_analyze_model_command(CLI::App& app, Action& action);
void add_verify_tracking_command(CLI::App& app, Action& action);
void add_certify_command(CLI::App& app, Action& action);
void add_tune_command(CLI::App& app, Action& action);
void add_plan_reference_command(CLI::App& app, Action& action);
void add_pipeline_command(CLI::App& app, Action& action);
void add_sweep_command(CLI::App& app, Action& action);
void add_fit_command(CLI::App& app, Action& action);
void add_design_experiment_command(CLI::App& app, Action& action);

}  // namespace yieldtrack::cli
