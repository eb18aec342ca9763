/// Stage 1 of `terrlab run`: everything that can be refused is refused here, before anything starts.
#include <fstream>
#include <sstream>

#include "common/config/config.h"
#include "scenarios/runner/commands/run_stages.h"

namespace terrlab::runner {

namespace fs = std::filesystem;

namespace {

Scenario load_with_options(const RunOptions& options) {
  std::vector<std::string> sets = options.sets;
  if (options.seed) sets.insert(sets.begin(), "seed=" + std::to_string(*options.seed));
  try {
    return load_scenario(options.scenario, sets);
  } catch (const config::Error& e) {
    throw BadRunInput(e.what());
  }
}

/// The recording `replay:` names, loaded and checked before anything starts: its step must be the run's, it
/// must last the run, and the run must not write over it.
std::unique_ptr<RecordingSource> load_replay(const Scenario& sc, const fs::path& out_dir) {
  const ReplaySettings& settings = *sc.replay;
  std::unique_ptr<RecordingSource> replay;
  try {
    replay = std::make_unique<RecordingSource>(settings.recording, settings.topics);
  } catch (const std::exception& e) {
    throw BadRunInput(settings.where + ": " + e.what());
  }
  std::ostringstream why;
  if (replay->step_ns() != sc.step().count()) {
    why << "the recording's step is " << replay->step_ns() * 1e-9 << " s, the scenario's step_s " << sc.step_s << " s";
  } else if (replay->last_step() < sc.steps()) {
    why << "the recording lasts " << static_cast<double>(replay->last_step()) * sc.step_s << " s, the scenario's duration_s "
        << sc.duration_s << " s";
  } else if (fs::exists(out_dir) && fs::equivalent(settings.recording.parent_path(), out_dir)) {
    why << "the run would overwrite the recording it replays (output " << out_dir.string() << ")";
  }
  if (!why.str().empty()) throw BadRunInput(settings.where + ": " + why.str());
  return replay;
}

/// The output folder with its logs/ and config/, and the resolved scenario in it.
void make_output_folder(const Scenario& sc, const fs::path& out_dir) {
  try {
    fs::create_directories(out_dir / "logs");
    fs::create_directories(out_dir / "config");
  } catch (const std::exception& e) {
    std::ostringstream why;
    why << "cannot create output folder " << out_dir << ": " << e.what();  // the folder quoted
    throw BadRunInput(why.str());
  }
  YAML::Emitter out;
  out << sc.resolved;
  write_text(out_dir / "scenario.yaml", std::string(out.c_str()) + "\n");
}

}  // namespace

void write_text(const fs::path& file, const std::string& text) {
  std::ofstream out(file);
  out << text;
  if (!out) throw std::runtime_error("cannot write " + file.string());
}

PreparedRun prepare_run(const RunOptions& options) {
  PreparedRun run;
  run.scenario = load_with_options(options);
  run.out_dir = options.out_dir ? *options.out_dir : fs::path(run.scenario.output_dir);
  run.scenario_dir = fs::absolute(options.scenario).parent_path();
  if (run.scenario.replay) run.replay = load_replay(run.scenario, run.out_dir);
  make_output_folder(run.scenario, run.out_dir);
  return run;
}

}  // namespace terrlab::runner
