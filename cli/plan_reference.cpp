// PLACEHOLDER until the 'plan-reference' command lands: it refuses to run (exit 1).
#include <iostream>

#include "cli/commands.h"

namespace yieldtrack::cli {

void add_plan_reference_command(CLI::App& app, Action& action) {
  auto* command = app.add_subcommand("plan-reference", "(not built yet)");
  command->callback([&action] {
    action = [] {
      std::cerr << "yieldtrack: 'plan-reference' is not implemented in this build\n";
      return 1;
    };
  });
}

}  // namespace yieldtrack::cli
