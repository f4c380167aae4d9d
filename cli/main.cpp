// yieldtrack: plan, verify and certify yield references for age-structured
// chemostats. Exit codes: 0 success, 2 bad input (the message names the
// field, the value and the rule), 1 internal or numerical failure.
#include <CLI/CLI.hpp>
#include <exception>
#include <iostream>

#include "cli/commands.h"
#include <yieldtrack/model/errors.h>

int main(int argc, char** argv) {
  using namespace yieldtrack;
  CLI::App app{
      "yieldtrack: yield-reference planning, tracking verification and certification\n"
      "for age-structured chemostats (McKendrick-von Foerster model).\n\n"
      "Example:\n  yieldtrack analyze-model examples/paper/model.json\n",
      "yieldtrack"};
  app.require_subcommand(1);
  cli::Action action;
  cli::add_analyze_model_command(app, action);
  cli::add_verify_tracking_command(app, action);
  cli::add_certify_command(app, action);
  cli::add_tune_command(app, action);
  cli::add_plan_reference_command(app, action);
  cli::add_pipeline_command(app, action);
  cli::add_sweep_command(app, action);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    int code = app.exit(e);
    return code == 0 ? 0 : 2;
  }
  try {
    return action ? action() : 2;
  } catch (const InputError& e) {
    std::cerr << "yieldtrack: error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "yieldtrack: internal error: " << e.what() << "\n";
    return 1;
  }
}
