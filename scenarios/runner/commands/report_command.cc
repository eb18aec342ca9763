#include "scenarios/runner/commands/report_command.h"

#include <unistd.h>

#include <iostream>
#include <memory>
#include <string>

#include <CLI/CLI.hpp>

#include "common/process/run_process.h"

namespace terrlab::runner {

namespace fs = std::filesystem;

namespace {
/// report.py beside the executable (copied there by the build), else in the source tree.
fs::path report_script() {
  std::error_code ec;
  const auto exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec && fs::exists(exe.parent_path() / "report.py")) return exe.parent_path() / "report.py";
  return fs::path(TERRLAB_REPORT_SOURCE_FILE);
}
}  // namespace

int make_report(const fs::path& run_dir) {
  const std::string python = "/usr/bin/python3";  // Debian's, where python3-matplotlib lives (TOOLCHAIN.md)
  const std::string script = report_script().string();
  const std::string dir = run_dir.string();
  if (access(python.c_str(), X_OK) != 0) {
    std::cerr << "terrlab report: " << python << " not found (install python3-matplotlib)\n";
    return 1;
  }
  if (!process::run({python, script, dir}).ok()) {
    std::cerr << "terrlab report: " << script << " failed for " << dir << "\n";
    return 1;
  }
  return 0;
}

void add_report_command(CLI::App& app, int& exit_code) {
  auto run_dir = std::make_shared<fs::path>();
  auto* cmd = app.add_subcommand("report", "regenerate report.html and its plots from a run folder");
  cmd->add_option("run_dir", *run_dir, "the run's output folder")->required()->check(CLI::ExistingDirectory);
  cmd->callback([run_dir, &exit_code] { exit_code = make_report(*run_dir); });
}

}  // namespace terrlab::runner
