// PLACEHOLDER until the 'analyze-model' command lands: it refuses to run (exit 1).
#include <iostream>

#include "cli/commands.h"

namespace yieldtrack::cli {

void add_analyze_model_command(CLI::App& app, Action& action) {
  auto* command = app.add_subcommand("analyze-model", "(not built yet)");
  command->callback([&action] {
    action = [] {
      std::cerr << "yieldtrack: 'analyze-model' is not implemented in this build\n";
      return 1;
    };
  });
}

}  // namespace yieldtrack::cli
