#include "scenarios/runner/progress.h"

#include <unistd.h>

#include <cstdio>

namespace terrlab::runner {

Progress::Progress(double sim_total_s)
    : enabled_(isatty(STDERR_FILENO) != 0), total_s_(sim_total_s), start_(std::chrono::steady_clock::now()), last_(start_) {}

void Progress::update(double sim_s) {
  if (!enabled_) return;
  const auto now = std::chrono::steady_clock::now();
  if (drawn_ && now - last_ < std::chrono::milliseconds(200)) return;
  last_ = now;
  drawn_ = true;
  const double wall = std::chrono::duration<double>(now - start_).count();
  const double rtf = wall > 0 ? sim_s / wall : 0.0;
  const double eta = rtf > 0 ? (total_s_ - sim_s) / rtf : 0.0;
  std::fprintf(stderr, "\r  sim %8.1f / %.1f s   %6.1fx real time   ETA %5.0f s ", sim_s, total_s_, rtf, eta);
  std::fflush(stderr);
}

void Progress::finish() {
  if (enabled_ && drawn_) std::fprintf(stderr, "\n");
}

}  // namespace terrlab::runner
