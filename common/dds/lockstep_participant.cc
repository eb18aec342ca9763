#include "common/dds/lockstep_participant.h"

#include <optional>

#include <spdlog/spdlog.h>

namespace terrlab::dds {

using std::chrono::nanoseconds;

LockstepParticipant::LockstepParticipant(Participant& participant, LockstepOptions options)
    : participant_(participant), options_(std::move(options)) {
  clock_ = std::make_unique<Reader<msg::ClockStep>>(participant_);
  ack_ = std::make_unique<Writer<msg::ClockAck>>(participant_);
  status_ = std::make_unique<Writer<msg::ParticipantStatus>>(participant_);
}

LockstepParticipant::~LockstepParticipant() = default;

uint64_t LockstepParticipant::rejected_samples() const {
  uint64_t n = clock_->rejected();
  for (const auto& in : inputs_) n += in->reader().rejected();
  return n;
}

void LockstepParticipant::publish_status(int state, const std::string& message, nanoseconds stamp) {
  msg::ParticipantStatus s;
  s.header().stamp_ns(stamp.count());
  s.participant(participant_.name());
  s.role(options_.role);
  s.state(static_cast<msg::ParticipantState>(state));
  s.last_step(last_step_);
  s.rejected_samples(rejected_samples());
  s.message(message);
  auto add = [](std::vector<msg::TopicMatch>& list, const std::string& topic, int matched) {
    msg::TopicMatch m;
    m.topic(topic);
    m.matched(static_cast<uint32_t>(matched));
    list.push_back(m);
  };
  // Match counts are for the discovery check only (READY); they depend on timing, and the run's own states
  // (RUNNING, FINISHED, FAILED) are recorded, so those carry none.
  if (state != static_cast<int>(msg::ParticipantState::READY)) {
    s.header().source(participant_.name());
    s.header().seq(++status_seq_);
    status_->write_raw(&s);
    return;
  }
  add(s.reads(), clock_->topic().name, clock_->matched_writers());
  for (const auto& in : inputs_) add(s.reads(), in->reader().topic().name, in->reader().matched_writers());
  add(s.writes(), ack_->topic().name, ack_->matched_readers());
  add(s.writes(), status_->topic().name, status_->matched_readers());
  for (const auto& out : outputs_) add(s.writes(), out->topic().name, out->matched_readers());
  // Discovery-time READY announcements vary in number with timing; they all carry seq 0 so that the
  // recorded run states (RUNNING, FINISHED, FAILED) get the same seq in every run.
  s.header().source(participant_.name());
  s.header().seq(state == static_cast<int>(msg::ParticipantState::READY) ? 0 : ++status_seq_);
  status_->write_raw(&s);
}

void LockstepParticipant::write_profile(double cpu_at_start) const {
  const auto dir = profile_dir();
  if (dir.empty()) return;
  PhaseTimer writes;
  for (const auto& out : outputs_) writes.add(out->write_time());
  write_phase_profile(dir / (participant_.name() + ".json"),
                      {{"wait_clock", &wait_clock_},
                       {"gather_inputs", &gather_},
                       {"step", &step_},
                       {"step_writes", &writes},
                       {"ack_write", &ack_->write_time()}},
                      thread_cpu_seconds() - cpu_at_start);
}

bool LockstepParticipant::run(const std::function<void(const StepContext&)>& on_step) {
  using namespace std::chrono_literals;
  participant_.enable();  // every endpoint exists now (ParticipantOptions::deferred_enable)
  // While waiting for the first step, re-announce READY whenever a match count changes.
  auto match_signature = [this] {
    std::vector<int> sig{clock_->matched_writers(), ack_->matched_readers(), status_->matched_readers()};
    for (const auto& in : inputs_) sig.push_back(in->reader().matched_writers());
    for (const auto& out : outputs_) sig.push_back(out->matched_readers());
    return sig;
  };
  auto announced = match_signature();
  publish_status(static_cast<int>(msg::ParticipantState::READY), "", 0ns);
  bool started = false;
  auto last_clock = std::chrono::steady_clock::now();
  double cpu_at_start = 0;

  for (;;) {
    if (options_.stop_requested && options_.stop_requested->load()) return false;
    // Take whatever is there even when the wait reports nothing: a wake-up can be missed (data arriving
    // between a take and the next wait), and the coordinator sends the next step only after our ack.
    std::vector<msg::ClockStep> steps;
    {
      std::optional<PhaseTimer::Scope> timed;
      if (started) timed.emplace(wait_clock_);
      clock_->wait_for_data(started ? 100ms : 20ms);
      steps = clock_->take();
    }
    if (steps.empty()) {
      if (!started) {
        auto now = match_signature();
        if (now != announced) {
          announced = now;
          publish_status(static_cast<int>(msg::ParticipantState::READY), "", 0ns);
        }
      }
      if (std::chrono::steady_clock::now() - last_clock > options_.clock_timeout) {
        spdlog::error("{}: no clock from the coordinator for {} s; leaving", participant_.name(),
                      std::chrono::duration_cast<std::chrono::seconds>(options_.clock_timeout).count());
        return false;
      }
      continue;
    }
    last_clock = std::chrono::steady_clock::now();
    for (const auto& step : steps) {
      const nanoseconds t(step.t_ns());
      if (step.command() == msg::ClockCommand::STOP) {
        write_profile(cpu_at_start);
        publish_status(static_cast<int>(msg::ParticipantState::FINISHED), "", t);
        status_->wait_for_acks(1s);
        return true;
      }
      StepContext ctx;
      ctx.step = step.step();
      ctx.t = t;
      ctx.step_length = nanoseconds(step.step_ns());
      ctx.t_prev = ctx.step == 0 ? t : t - ctx.step_length;
      const nanoseconds until = ctx.step == 0 ? nanoseconds(-1) : ctx.t_prev;
      {
        PhaseTimer::Scope timed(gather_);
        for (auto& in : inputs_) in->gather(until, step.written(), options_.ack_timeout);
      }
      last_step_ = ctx.step;
      if (!started) {
        started = true;
        cpu_at_start = thread_cpu_seconds();
        publish_status(static_cast<int>(msg::ParticipantState::RUNNING), "", t);
      }
      try {
        PhaseTimer::Scope timed(step_);
        on_step(ctx);
      } catch (const std::exception& e) {
        publish_status(static_cast<int>(msg::ParticipantState::FAILED), e.what(), t);
        status_->wait_for_acks(1s);
        throw;
      }
      if (ctx.step == 0) status_->wait_for_acks(options_.ack_timeout);  // RUNNING is recorded with step 0
      msg::ClockAck ack;
      ack.header().stamp_ns(t.count());
      ack.step(ctx.step);
      ack.participant(participant_.name());
      ack.rejected_samples(rejected_samples());
      for (const auto& out : outputs_) {
        for (const auto& [source, count] : out->written()) {
          msg::WriterCount c;
          c.source(source);
          c.topic(out->topic().name);
          c.count(count);
          ack.written().push_back(c);
        }
      }
      ack_->write(ack);
    }
  }
}

}  // namespace terrlab::dds
