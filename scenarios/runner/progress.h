#pragma once
/// The progress line on a terminal: sim time, real-time factor, ETA. Silent when stderr is not a terminal.
#include <chrono>

namespace terrlab::runner {

class Progress {
 public:
  explicit Progress(double sim_total_s);
  /// Redraws at most 5 times a second.
  void update(double sim_s);
  /// Ends the line.
  void finish();

 private:
  bool enabled_;
  double total_s_;
  std::chrono::steady_clock::time_point start_, last_;
  bool drawn_ = false;
};

}  // namespace terrlab::runner
