#pragma once
/// `terrlab scenario keys [SECTION] [--format text|md]`: every key a scenario file accepts, with its type,
/// default, unit, range or choices and a one-line doc, printed from the key tables the readers validate with
/// (scenario_keys.h), grouped by top-level section (`top` holds the top-level values: name, seed, ...).
#include <ostream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "common/config/key_table.h"

namespace terrlab::runner {

struct KeysOptions {
  std::string section;          ///< empty: all
  std::string format = "text";  ///< text (aligned columns) | md (Markdown tables)
};

/// The group names in listing order: "top", then the top-level sections.
std::vector<std::string> key_sections(const config::KeyTable& root);

/// Prints the listing of `root` on `out` and returns 0; an unknown section: one line on `err` naming the known
/// ones, and 2.
int print_keys(const config::KeyTable& root, const KeysOptions& options, std::ostream& out, std::ostream& err);

/// Adds `scenario keys`; it sets exit_code. exit_code must outlive app.
void add_scenario_command(CLI::App& app, int& exit_code);

}  // namespace terrlab::runner
