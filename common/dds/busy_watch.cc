#include "common/dds/busy_watch.h"

#include <utility>

namespace terrlab::dds {

BusyWatch::BusyWatch(CpuTime cpu_time, double busy_share, std::chrono::nanoseconds window)
    : cpu_time_(std::move(cpu_time)), busy_share_(busy_share), window_(window) {}

void BusyWatch::sample(Clock::time_point now, const std::vector<std::string>& names) {
  if (!cpu_time_) return;
  if (last_sample_ && now - *last_sample_ < window_ / 2) return;
  last_sample_ = now;
  for (const auto& name : names) {
    const auto cpu = cpu_time_(name);
    if (!cpu) continue;
    auto& s = samples_[name];
    s.push_back({now, *cpu});
    // Keep the newest sample older than the window and everything after it.
    while (s.size() > 2 && now - s[1].t >= window_) s.pop_front();
  }
}

bool BusyWatch::busy(Clock::time_point now, const std::string& name) {
  if (!cpu_time_) return false;
  const auto it = samples_.find(name);
  if (it == samples_.end()) return false;
  const Sample* base = nullptr;
  for (const auto& s : it->second) {
    if (now - s.t >= window_) base = &s;
  }
  const auto cpu = cpu_time_(name);
  if (!base || !cpu) return false;
  const double used_s = std::chrono::duration<double>(*cpu - base->cpu).count();
  const double wall_s = std::chrono::duration<double>(now - base->t).count();
  return used_s >= busy_share_ * wall_s;
}

}  // namespace terrlab::dds
