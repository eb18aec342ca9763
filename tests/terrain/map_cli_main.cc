// Test-only driver for `terrlab map ...`: the same subcommand the terrlab executable links.
#include <CLI/CLI.hpp>

#include "scenarios/runner/commands/map_command.h"

int main(int argc, char** argv) {
  CLI::App app{"terrain_map_cli: test driver for the terrlab map subcommand"};
  app.require_subcommand(1);
  int exit_code = 0;
  terrlab::runner::add_map_command(app, exit_code);
  CLI11_PARSE(app, argc, argv);
  return exit_code;
}
