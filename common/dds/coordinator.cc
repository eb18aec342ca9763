#include "common/dds/coordinator.h"

#include "common/dds/validate.h"

#include <spdlog/spdlog.h>

#include <mutex>
#include <sstream>


namespace terrlab::dds {

namespace fdds = eprosima::fastdds::dds;
using namespace std::chrono_literals;
using Clock = std::chrono::steady_clock;

namespace {
std::string handle_key(const fdds::InstanceHandle_t& h) {
  std::ostringstream os;
  for (int i = 0; i < 16; ++i) os << static_cast<int>(h.value[i]) << '.';
  return os.str();
}
}  // namespace

Coordinator::Coordinator(Participant& participant, CoordinatorOptions options, CoordinatorHooks hooks,
                         std::vector<const UntypedReader*> local_readers,
                         std::vector<const UntypedWriter*> local_writers)
    : participant_(participant),
      options_(std::move(options)),
      hooks_(std::move(hooks)),
      local_readers_(std::move(local_readers)),
      local_writers_(std::move(local_writers)),
      expected_(options_.expected.begin(), options_.expected.end()),
      busy_(hooks_.cpu_time) {
  clock_ = std::make_unique<Writer<msg::ClockStep>>(participant_);
  acks_ = std::make_unique<Reader<msg::ClockAck>>(participant_);
  status_reader_ = std::make_unique<Reader<msg::ParticipantStatus>>(participant_);
  if (options_.realtime) pacer_ = std::make_unique<RealtimePacer>(options_.step_length);
}

Coordinator::~Coordinator() = default;

void Coordinator::drain_statuses() {
  fdds::SampleInfo info;
  msg::ParticipantStatus s;
  auto& reader = status_reader_->dds();
  while (reader.take_next_sample(&s, &info) == ReturnCode_t::RETCODE_OK) {
    if (!info.valid_data) continue;
    if (auto problem = validate(s)) {
      spdlog::warn("coordinator: rejected ParticipantStatus: {}", *problem);
      continue;
    }
    const std::string key = handle_key(info.publication_handle);
    auto known = writer_of_.find(key);
    if (known == writer_of_.end()) {
      for (const auto& [k, name] : writer_of_) {
        if (name == s.participant()) {
          throw RunAborted("two participants are named '" + s.participant() + "'; names must be unique in a run");
        }
      }
      writer_of_[key] = s.participant();
    }
    statuses_[s.participant()] = s;
    if (hooks_.status) hooks_.status(s);
    if (s.state() == msg::ParticipantState::FAILED) {
      throw RunAborted("participant '" + s.participant() + "' failed at step " + std::to_string(s.last_step()) +
                           ": " + s.message(),
                       s.participant());
    }
  }
}

void Coordinator::check_health() {
  drain_statuses();
  if (hooks_.poll) hooks_.poll();
}

namespace {
/// 'a', 'b', 'c': the participants a message names.
std::string quoted(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& name : names) out += (out.empty() ? "'" : ", '") + name + "'";
  return out;
}
}  // namespace

bool Coordinator::keep_waiting(uint64_t k, const std::vector<std::string>& late, Clock::time_point wait_start) {
  const auto now = Clock::now();
  if (k == 0 || now - wait_start > options_.busy_step_timeout) return false;
  for (const auto& name : late) {
    if (!busy_.busy(now, name)) return false;
  }
  if (!said_busy_) {
    spdlog::warn("step {}: participant {} still computing after {:.1f} s (its CPU time grows); waiting up to {:.0f} s", k,
                 quoted(late), std::chrono::duration<double>(now - wait_start).count(),
                 std::chrono::duration<double>(options_.busy_step_timeout).count());
    said_busy_ = true;
  }
  return true;
}

bool Coordinator::discovery_complete(std::string* missing) const {
  // Count the endpoints of every topic across participants and this process.
  std::map<std::string, int> readers, writers;
  for (const auto& [name, s] : statuses_) {
    for (const auto& m : s.reads()) ++readers[m.topic()];
    for (const auto& m : s.writes()) ++writers[m.topic()];
  }
  for (const auto* r : local_readers_) ++readers[r->topic().name];
  for (const auto* w : local_writers_) ++writers[w->topic().name];
  ++readers[acks_->topic().name];
  ++readers[status_reader_->topic().name];
  ++writers[clock_->topic().name];

  auto short_of = [&](const std::string& who, const std::string& topic, const char* what, int have, int want) {
    if (have >= want) return false;
    if (missing) {
      *missing = who + " has matched " + std::to_string(have) + " of " + std::to_string(want) + " " + what + " of " + topic;
    }
    return true;
  };
  // Every participant that has not announced itself is named (with where it should run), not only the first.
  std::vector<std::string> silent;
  for (const auto& name : options_.expected) {
    if (statuses_.count(name)) continue;
    auto where = options_.where.find(name);
    silent.push_back("'" + name + "'" + (where == options_.where.end() ? "" : " (" + where->second + ")"));
  }
  if (!silent.empty()) {
    if (missing) {
      *missing = std::to_string(silent.size()) + " of " + std::to_string(options_.expected.size()) +
                 " participants have not announced themselves: ";
      for (std::size_t i = 0; i < silent.size(); ++i) *missing += (i ? ", " : "") + silent[i];
    }
    return false;
  }
  for (const auto& name : options_.expected) {
    auto it = statuses_.find(name);
    for (const auto& m : it->second.writes()) {
      if (short_of("'" + name + "'", m.topic(), "readers", static_cast<int>(m.matched()), readers[m.topic()])) return false;
    }
    for (const auto& m : it->second.reads()) {
      if (short_of("'" + name + "'", m.topic(), "writers", static_cast<int>(m.matched()), writers[m.topic()])) return false;
    }
  }
  for (const auto* r : local_readers_) {
    if (short_of("the recorder", r->topic().name, "writers", r->matched_writers(), writers[r->topic().name])) return false;
  }
  for (const auto* w : local_writers_) {
    if (short_of("the replayer", w->topic().name, "readers", w->matched_readers(), readers[w->topic().name])) return false;
  }
  if (short_of("the coordinator", clock_->topic().name, "readers", clock_->matched_readers(), readers[clock_->topic().name])) return false;
  if (short_of("the coordinator", acks_->topic().name, "writers", acks_->matched_writers(), writers[acks_->topic().name])) return false;
  return true;
}

void Coordinator::wait_ready() {
  participant_.enable();  // ParticipantOptions::deferred_enable
  const auto deadline = Clock::now() + options_.ready_timeout;
  std::string missing;
  for (;;) {
    check_health();
    if (discovery_complete(&missing)) return;
    if (Clock::now() > deadline) {
      throw RunAborted(fmt::format("participants not ready after {:g} s: {}", options_.ready_timeout.count() / 1000.0, missing));
    }
    status_reader_->wait_for_data(20ms);
  }
}

std::vector<msg::WriterCount> Coordinator::written_counts() const {
  auto all = written_;
  for (const auto* w : local_writers_) {
    for (const auto& [source, count] : w->written()) all[{source, w->topic().name}] = count;
  }
  std::vector<msg::WriterCount> out;
  for (const auto& [key, count] : all) {
    msg::WriterCount c;
    c.source(key.first);
    c.topic(key.second);
    c.count(count);
    out.push_back(c);
  }
  return out;
}

void Coordinator::publish_step(uint64_t k, msg::ClockCommand command) {
  msg::ClockStep s;
  s.written(written_counts());
  s.header().stamp_ns(static_cast<int64_t>(k) * options_.step_length.count());
  s.step(k);
  s.t_ns(s.header().stamp_ns());
  s.step_ns(options_.step_length.count());
  s.command(command);
  {
    PhaseTimer::Scope timed(publish_time_);
    clock_->write(s);
  }
  last_step_ = s;
  if (hooks_.step_sent) {
    PhaseTimer::Scope timed(hooks_time_);
    hooks_.step_sent(s);
  }
}

void Coordinator::run() {
  for (uint64_t k = 0; k <= options_.steps; ++k) {
    if (pacer_) pacer_->wait_until_due(k, [this] { check_health(); });
    run_step(k);
    if (pacer_) pacer_->finished(k);
  }
}

void Coordinator::run_step(uint64_t k) {
  step_ = k;
  publish_step(k, msg::ClockCommand::STEP);
  // Step 0 is the first exchange of data (shared-memory segments, first samples of every writer) and can take
  // long on a loaded machine; it gets the ready timeout, every later step the step timeout.
  const auto deadline = Clock::now() + (k == 0 ? options_.ready_timeout : options_.step_timeout);
  std::map<std::string, msg::ClockAck> acked;
  const auto wait_start = Clock::now();
  said_busy_ = false;
  busy_.reset();
  while (acked.size() < expected_.size()) {
    for (auto& ack : acks_->take()) {
      if (ack.step() == k && expected_.count(ack.participant())) acked[ack.participant()] = std::move(ack);
    }
    if (acked.size() == expected_.size()) break;
    if (!acks_->wait_for_data(20ms)) {
      check_health();
      std::vector<std::string> late;
      for (const auto& name : expected_) {
        if (!acked.count(name)) late.push_back(name);
      }
      busy_.sample(Clock::now(), late);
      if (Clock::now() > deadline && !keep_waiting(k, late, wait_start)) {
        const auto timeout = k == 0 ? options_.ready_timeout : options_.step_timeout;
        const double waited = said_busy_ ? std::chrono::duration<double>(Clock::now() - wait_start).count()
                                         : static_cast<double>(timeout.count()) / 1000.0;
        throw RunAborted("participant " + quoted(late) + " did not acknowledge step " + std::to_string(k) + " (t = " +
                             std::to_string(static_cast<double>(last_step_.t_ns()) * 1e-9) + " s) within " +
                             std::to_string(waited) + " s (" + (said_busy_ ? "busy computing all along" : "hung?") +
                             ")",
                         late.front());
      }
    }
  }
  wait_time_.add(Clock::now() - wait_start);
  if (k % 64 == 0) check_health();
  for (const auto& [name, ack] : acked) {
    for (const auto& c : ack.written()) written_[{c.source(), c.topic()}] = c.count();
  }
  if (hooks_.step_done) {
    PhaseTimer::Scope timed(hooks_time_);
    std::vector<msg::ClockAck> sorted;
    for (auto& [name, ack] : acked) sorted.push_back(std::move(ack));
    hooks_.step_done(last_step_, sorted);
  }
}

void Coordinator::stop(const std::string& gone) {
  try {
    publish_step(step_ + 1, msg::ClockCommand::STOP);
    clock_->wait_for_acks(500ms);
    const auto deadline = Clock::now() + options_.finish_timeout;
    auto all_finished = [&] {
      for (const auto& name : options_.expected) {
        if (name == gone) continue;
        auto it = statuses_.find(name);
        if (it == statuses_.end()) continue;  // never announced itself (not discovered): it cannot finish
        const auto state = it->second.state();
        if (state != msg::ParticipantState::FINISHED && state != msg::ParticipantState::FAILED) return false;
      }
      return true;
    };
    while (!all_finished() && Clock::now() < deadline) {
      status_reader_->wait_for_data(20ms);
      try {
        drain_statuses();
      } catch (const RunAborted& e) {
        spdlog::warn("while stopping: {}", e.what());
      }
    }
  } catch (const std::exception& e) {
    spdlog::warn("coordinator: stopping: {}", e.what());
  }
}

}  // namespace terrlab::dds
