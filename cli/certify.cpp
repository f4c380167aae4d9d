// PLACEHOLDER until the 'certify' command lands: it refuses to run (exit 1).
#include <iostream>

#include "cli/commands.h"

namespace yieldtrack::cli {

void add_certify_command(CLI::App& app, Action& action) {
  auto* command = app.add_subcommand("certify", "(not built yet)");
  command->callback([&action] {
    action = [] {
      std::cerr << "yieldtrack: 'certify' is not implemented in this build\n";
      return 1;
    };
  });
}

}  // namespace yieldtrack::cli
