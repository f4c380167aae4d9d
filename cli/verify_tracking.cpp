// PLACEHOLDER until the 'verify-tracking' command lands: it refuses to run (exit 1).
#include <iostream>

#include "cli/commands.h"

namespace yieldtrack::cli {

void add_verify_tracking_command(CLI::App& app, Action& action) {
  auto* command = app.add_subcommand("verify-tracking", "(not built yet)");
  command->callback([&action] {
    action = [] {
      std::cerr << "yieldtrack: 'verify-tracking' is not implemented in this build\n";
      return 1;
    };
  });
}

}  // namespace yieldtrack::cli
