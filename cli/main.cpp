// yieldtrack: plan, verify and certify yield references for age-structured
// chemostats. Exit codes: 0 success, 2 bad input (the message names the
// field, the value and the rule), 1 internal or numerical failure.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <exception>
#include <iostream>
#include <string>
#include <vector>

#include "cli/commands.h"
#include <yieldtrack/io/json_util.h>
#include <yieldtrack/io/temporary_files.h>
#include <yieldtrack/model/errors.h>

int main(int argc, char** argv) {
  using namespace yieldtrack;
  CLI::App app{
      "yieldtrack: yield-reference planning, tracking verification and certification\n"
      "for age-structured chemostats (McKendrick-von Foerster model).\n\n"
      "Example:\n  yieldtrack analyze-model examples/paper/model.json\n",
      "yieldtrack"};
  app.set_version_flag("--version", std::string("yieldtrack ") + YIELDTRACK_VERSION);
  app.require_subcommand(1);
  cli::Action action;
  cli::add_analyze_model_command(app, action);
  cli::add_verify_tracking_command(app, action);
  cli::add_certify_command(app, action);
  cli::add_tune_command(app, action);
  cli::add_plan_reference_command(app, action);
  cli::add_pipeline_command(app, action);
  cli::add_sweep_command(app, action);
  cli::add_fit_command(app, action);
  cli::add_design_experiment_command(app, action);
  if (argc > 1 && argv[1][0] != '-') {  // name the unknown command, suggest the nearest
    std::vector<std::string> names;
    for (const CLI::App* sub : app.get_subcommands({})) names.push_back(sub->get_name());
    if (std::find(names.begin(), names.end(), argv[1]) == names.end()) {
      const std::string near = io::closest_key(argv[1], names);
      std::cerr << "yieldtrack: error: " << argv[1] << ": unknown command"
                << (near.empty() ? "" : "; did you mean " + near + "?")
                << " (yieldtrack --help lists the commands)\n";
      return 2;
    }
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    int code = app.exit(e);
    return code == 0 ? 0 : 2;
  }
  io::remove_temporaries_on_interrupt();  // no half-written outputs left on Ctrl-C
  try {
    return action ? action() : 2;
  } catch (const InputError& e) {
    std::cerr << "yieldtrack: error: " << e.what() << "\n";
    return 2;
  } catch (const NumericalError& e) {  // a limit was hit: the message says which
    std::cerr << "yieldtrack: error: " << e.what() << "\n";
    return 1;
  } catch (const std::exception& e) {  // our bug
    std::cerr << "yieldtrack: internal error: " << e.what() << "\n";
    return 1;
  }
}
