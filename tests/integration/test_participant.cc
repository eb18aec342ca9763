/// A small lockstep participant for integration tests and the barrier benchmark (not shipped).
/// Each step it consumes its inputs, folds them into a running checksum and publishes samples whose
/// payload depends on that checksum, so any non-determinism in what was consumed shows in the recording.
///   test_participant --name N --domain D [--publish VehicleTruth,BathyPing] [--subscribe NavSolution]
///                    [--samples-per-step 1] [--beams 16] [--crash-at K] [--hang-at K] [--fail-at K] [--sensor mbes]
#include <csignal>
#include <fstream>
#include <cmath>
#include <limits>
#include <thread>

#include <CLI/CLI.hpp>
#include <spdlog/spdlog.h>

#include "common/dds/lockstep_participant.h"
#include "common/dds/node_options.h"

using namespace terrlab;
using namespace terrlab::dds;

namespace {

uint64_t mix(uint64_t acc, uint64_t v) {
  acc ^= v + 0x9e3779b97f4a7c15ULL + (acc << 6) + (acc >> 2);
  return acc;
}

uint64_t fold_header(uint64_t acc, const msg::Header& h) {
  acc = mix(acc, static_cast<uint64_t>(h.stamp_ns()));
  acc = mix(acc, h.seq());
  for (char c : h.source()) acc = mix(acc, static_cast<unsigned char>(c));
  return acc;
}

double as_value(uint64_t acc) { return static_cast<double>(acc % 100000) / 100.0; }

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"TerrLab test participant"};
  NodeOptions node;
  add_node_options(app, node);
  std::vector<std::string> publish, subscribe;
  int samples_per_step = 1;
  int beams = 16;
  long long crash_at = -1, hang_at = -1, fail_at = -1, busy_at = -1;
  double busy_s = 0;
  int corrupt_every = 0;
  long long touch_at = -1;
  std::string touch_file;
  std::string sensor = "mbes";
  app.add_option("--publish", publish, "topics to publish")->delimiter(',');
  app.add_option("--subscribe", subscribe, "topics to consume")->delimiter(',');
  app.add_option("--samples-per-step", samples_per_step)->check(CLI::Range(1, 1000));
  app.add_option("--beams", beams)->check(CLI::Range(0, 4096));
  app.add_option("--crash-at", crash_at, "abort() at this step");
  app.add_option("--hang-at", hang_at, "stop responding at this step");
  app.add_option("--fail-at", fail_at, "throw (report FAILED) at this step");
  app.add_option("--busy-at", busy_at, "compute (spin on the CPU) for --busy-s seconds at this step");
  app.add_option("--busy-s", busy_s);
  app.add_option("--touch-at", touch_at, "create --touch-file when this step starts (tests wait for it)");
  app.add_option("--touch-file", touch_file);
  app.add_option("--sensor", sensor, "BathyPing.sensor of what it publishes (a marker for wire checks)");
  app.add_option("--corrupt-every", corrupt_every,
                 "make every Nth step's samples invalid: NaN, out-of-range enum, beams over the bound (in turn)");
  CLI11_PARSE(app, argc, argv);
  start_node(node);

  try {
    node.participant.deferred_enable = !node.participant.security_dir.empty();  // as node_main
    Participant participant(node.participant);
    LockstepParticipant lockstep(participant, LockstepOptions{"test", std::chrono::milliseconds(10000),
                                                              std::chrono::milliseconds(60000), &stop_requested()});
    LockstepInput<msg::VehicleTruth>* in_truth = nullptr;
    LockstepInput<msg::NavSolution>* in_nav = nullptr;
    LockstepInput<msg::BathyPing>* in_ping = nullptr;
    for (const auto& t : subscribe) {
      if (t == "VehicleTruth") in_truth = &lockstep.subscribe<msg::VehicleTruth>();
      else if (t == "NavSolution") in_nav = &lockstep.subscribe<msg::NavSolution>();
      else if (t == "BathyPing") in_ping = &lockstep.subscribe<msg::BathyPing>();
      else throw std::invalid_argument("test_participant cannot subscribe to " + t);
    }
    Writer<msg::VehicleTruth>* out_truth = nullptr;
    Writer<msg::NavSolution>* out_nav = nullptr;
    Writer<msg::BathyPing>* out_ping = nullptr;
    for (const auto& t : publish) {
      if (t == "VehicleTruth") out_truth = &lockstep.publish<msg::VehicleTruth>();
      else if (t == "NavSolution") out_nav = &lockstep.publish<msg::NavSolution>();
      else if (t == "BathyPing") out_ping = &lockstep.publish<msg::BathyPing>();
      else throw std::invalid_argument("test_participant cannot publish " + t);
    }

    uint64_t acc = 1469598103934665603ULL;
    for (char c : node.participant.name) acc = mix(acc, static_cast<unsigned char>(c));
    lockstep.run([&](const StepContext& ctx) {
      const auto k = static_cast<long long>(ctx.step);
      if (k == touch_at && !touch_file.empty()) std::ofstream(touch_file) << k << "\n";
      if (k == crash_at) std::abort();
      if (k == hang_at) {
        for (;;) std::this_thread::sleep_for(std::chrono::seconds(1));
      }
      if (k == busy_at) {
        const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(busy_s);
        volatile uint64_t spin = 0;
        while (std::chrono::steady_clock::now() < until) spin = spin + 1;
      }
      if (k == fail_at) throw std::runtime_error("asked to fail at step " + std::to_string(k));
      if (in_truth) for (const auto& s : in_truth->samples()) acc = mix(fold_header(acc, s.header()), static_cast<uint64_t>(s.depth_m() * 100));
      if (in_nav) for (const auto& s : in_nav->samples()) acc = mix(fold_header(acc, s.header()), static_cast<uint64_t>(s.depth_m() * 100));
      if (in_ping) for (const auto& s : in_ping->samples()) acc = mix(fold_header(acc, s.header()), s.beams().size());
      // Which kind of corruption this step carries (0 = none).
      const int corrupt = corrupt_every > 0 && k > 0 && k % corrupt_every == 0 ? 1 + static_cast<int>((k / corrupt_every) % 3) : 0;
      for (int i = 0; i < samples_per_step; ++i) {
        // Exact stamps spread over (t_prev, t]; step 0 stamps everything at 0.
        const int64_t stamp = ctx.step == 0 ? 0
                                            : ctx.t_prev.count() + (ctx.t - ctx.t_prev).count() * (i + 1) / samples_per_step;
        acc = mix(acc, static_cast<uint64_t>(stamp));
        if (out_truth) {
          msg::VehicleTruth s;
          s.header().stamp_ns(stamp);
          s.lat_rad(0.6);
          s.lon_rad(-2.1);
          s.depth_m(as_value(acc));
          s.heading_rad(std::fmod(static_cast<double>(k) * 0.01, 6.28));
          if (corrupt) s.depth_m(std::nan(""));
          out_truth->write(s);
        }
        if (out_nav) {
          msg::NavSolution s;
          s.header().stamp_ns(stamp);
          s.lat_rad(0.6);
          s.lon_rad(-2.1);
          s.depth_m(as_value(acc));
          s.north_std_m(1.0);
          s.east_std_m(1.0);
          out_nav->write(s);
        }
        if (out_ping) {
          msg::BathyPing s;
          s.header().stamp_ns(stamp);
          s.sensor(sensor);
          s.geometry(msg::BeamGeometry::RANGE_B);
          s.beams().resize(static_cast<std::size_t>(beams));
          for (int b = 0; b < beams; ++b) {
            auto& beam = s.beams()[static_cast<std::size_t>(b)];
            beam.triple({20.0 + as_value(mix(acc, static_cast<uint64_t>(b))), 0.0, 0.5});
            beam.valid(true);
          }
          if (corrupt == 1) s.beams()[0].triple({std::numeric_limits<double>::infinity(), 0.0, 0.5});
          if (corrupt == 2) s.geometry(static_cast<msg::BeamGeometry>(7));
          if (corrupt == 3) s.beams().resize(5000, s.beams().empty() ? msg::Beam() : s.beams()[0]);
          out_ping->write(s);
        }
      }
    });
    spdlog::info("{}: finished, checksum {:016x}", node.participant.name, acc);
    return 0;
  } catch (const std::exception& e) {
    spdlog::error("{}: {}", node.participant.name, e.what());
    return 1;
  }
}
