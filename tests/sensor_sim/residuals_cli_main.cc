// Test-only driver for `terrlab sensor residuals ...`: the same subcommand the terrlab executable links.
#include <CLI/CLI.hpp>

#include "scenarios/runner/commands/residuals_command.h"

int main(int argc, char** argv) {
  CLI::App app{"sensor_residuals_cli: test driver for the terrlab sensor subcommand"};
  app.require_subcommand(1);
  int exit_code = 0;
  terrlab::sensor::add_sensor_command(app, exit_code);
  CLI11_PARSE(app, argc, argv);
  return exit_code;
}
