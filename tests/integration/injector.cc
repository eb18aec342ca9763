/// An attacker for the security tests (not shipped): a plain DDS participant outside the lockstep that keeps
/// publishing wild BathyPing and/or PositionFix samples on a run's domain until SIGTERM, with or without DDS
/// Security (--security-dir, with whatever certificates and permissions it was given).
///   injector --name N --domain D [--security-dir DIR] [--topics BathyPing,PositionFix] [--rate-hz 50]
/// Its log says, per topic, whether its writer could be created and, as it happens, every change in the number of
/// readers it matches; it exits 0 after SIGTERM whatever happened (the tests judge by what reached the recorder).
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <memory>
#include <thread>

#include <CLI/CLI.hpp>
#include <spdlog/spdlog.h>

#include "common/dds/endpoints.h"
#include "common/dds/node_options.h"

using namespace terrlab;
using namespace terrlab::dds;

int main(int argc, char** argv) {
  CLI::App app{"TerrLab injector (security tests)"};
  NodeOptions node;
  add_node_options(app, node);
  std::vector<std::string> topics = {"BathyPing"};
  double rate_hz = 50;
  app.add_option("--topics", topics, "BathyPing, PositionFix")->delimiter(',');
  app.add_option("--rate-hz", rate_hz)->check(CLI::Range(1.0, 1000.0));
  CLI11_PARSE(app, argc, argv);
  start_node(node);

  std::unique_ptr<Participant> participant;
  try {
    participant = std::make_unique<Participant>(node.participant);
  } catch (const std::exception& e) {
    spdlog::error("injector: participant refused: {}", e.what());
    while (!stop_requested()) std::this_thread::sleep_for(std::chrono::milliseconds(20));
    return 0;
  }
  std::unique_ptr<Writer<msg::BathyPing>> ping;
  std::unique_ptr<Writer<msg::PositionFix>> fix;
  for (const auto& t : topics) {
    try {
      if (t == "BathyPing") ping = std::make_unique<Writer<msg::BathyPing>>(*participant);
      else if (t == "PositionFix") fix = std::make_unique<Writer<msg::PositionFix>>(*participant);
      else throw std::invalid_argument("injector cannot publish " + t);
      spdlog::info("injector: writer for {} created", t);
    } catch (const DdsError& e) {
      spdlog::error("injector: writer for {} refused: {}", t, e.what());
    }
  }
  std::map<std::string, int> max_matched;
  // Logged as it happens: a test may have to kill the injector before it can summarise.
  auto note_matched = [&](const std::string& topic, int n) {
    if (n != max_matched[topic]) spdlog::info("injector: {} now matched by {} readers", topic, n);
    max_matched[topic] = std::max(max_matched[topic], n);
  };
  const auto period = std::chrono::duration<double>(1.0 / rate_hz);
  int64_t k = 0;
  while (!stop_requested()) try {
    // Stamps from 0 up in 0.1 s steps: inside the run, so a consumer that took them would use them.
    const int64_t stamp = (k % 600) * 100'000'000;
    if (ping) {
      msg::BathyPing s;
      s.header().stamp_ns(stamp);
      s.sensor("mbes");
      s.geometry(msg::BeamGeometry::RANGE_B);
      s.beams().resize(64);
      for (std::size_t b = 0; b < s.beams().size(); ++b) {
        s.beams()[b].triple({3000.0 + static_cast<double>(b), 0.3, 0.2});  // seabed 3 km away: wild
        s.beams()[b].valid(true);
      }
      ping->write(s);
      note_matched("BathyPing", ping->matched_readers());
    }
    if (fix) {
      msg::PositionFix s;
      s.header().stamp_ns(stamp);
      s.estimator("pmf");
      s.lat_rad(0.1);  // thousands of km from any scenario's area
      s.lon_rad(0.2);
      s.cov_NED_m2({1, 0, 0, 0, 1, 0, 0, 0, 1});
      s.status(msg::FixStatus::CONVERGED);
      fix->write(s);
      note_matched("PositionFix", fix->matched_readers());
    }
    ++k;
    std::this_thread::sleep_for(period);
  } catch (const DdsError& e) {
    spdlog::warn("injector: {}", e.what());  // a full history: keep trying
    std::this_thread::sleep_for(period);
  }
  for (const auto& [t, n] : max_matched) spdlog::info("injector: {} matched at most {} readers, {} samples written", t, n, k);
  // No DDS teardown: deleting a participant whose handshakes keep failing can take tens of seconds.
  spdlog::default_logger()->flush();
  std::fflush(nullptr);
  std::_Exit(0);
}
