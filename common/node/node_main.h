#pragma once
/// One main for every TerrLab node (in the spirit of libcosim's slave and Drake's systems): the component
/// provides an adapter that maps its inputs to its outputs per lockstep step; node_main<Adapter> owns the
/// rest -- the command line (dds::add_node_options), the --config file and its paths (NodeFile), the
/// participant and its LockstepParticipant, the exit codes and the component's metrics file.
///
///   int main(int argc, char** argv) { return terrlab::node::node_main<terrlab::nav::NavAdapter>(argc, argv); }
///
/// The adapter (no DDS in it: its tests drive it with plain vectors, ports.h):
///   class Adapter {
///    public:
///     static constexpr const char* kRole = "terrain_nav";    // lockstep role (ParticipantStatus.role)
///     static constexpr const char* kAbout = "TerrLab ...";    // --help
///     using Config = ...;                                      // what setup needs, plain values
///     using Inputs = node::Inputs<msg::A, ...>;                // subscribed in this order
///     using Outputs = node::Outputs<msg::B, ...>;              // published in this order
///     static Config read_config(node::NodeFile& file);         // 1. its sections and the data they name
///     Adapter(Config config, const std::string& name);         // 2. setup: the models (tests make Config)
///     bool subscribes(std::size_t input) const;                //    optional: inputs it does not need
///     void step(const dds::StepContext&, const Inputs&, Outputs&);  // 3. every step, from step 0
///     nlohmann::ordered_json finish();                         // 4. after the run: log, metrics (null: none)
///   };
/// `name` is the participant's (--name): the prefix of its log lines and the source of what it publishes.
/// Call order: read_config, unknown keys checked (NodeFile::finish), setup, participant, step k = 0, 1, ...
/// until STOP (or a stop request, or a lost clock), finish. Inputs of step k are the samples produced at
/// steps < k (LockstepParticipant); outputs are written when step() returns, before the step's ack.
///
/// Exit codes (the runner reports them as "exited with status N"):
///   0  the run ended (STOP, SIGINT/SIGTERM, or no clock any more) and the metrics were written;
///   1  the run failed: the participant could not be made, a step threw (reported as a FAILED status
///      naming the node), or the metrics file could not be written;
///   2  bad invocation or configuration: command line, --config missing or invalid, or setup failed
///      (a file it names unreadable, a model that cannot be built) -- before the node joins the run;
///   3  the run ended and the metrics were written, but the DDS teardown after it had not returned
///      kTeardownDeadlineS later: the node logged its threads' stacks and left without it (exit_deadline.h).
/// Every failure is logged as one line "<name>: <what>".
#include <cstddef>
#include <exception>
#include <memory>
#include <optional>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "common/core/exit_deadline.h"
#include "common/dds/lockstep_participant.h"
#include "common/dds/node_options.h"
#include "common/node/node_file.h"
#include "common/node/ports.h"

namespace terrlab::node {

enum ExitCode : int { kFinished = 0, kRunFailed = 1, kBadConfig = 2,
                     kFinishedTeardownAbandoned = core::kExitTeardownAbandoned };

/// How long a node's teardown may take after its last output (the runner waits run.finish_timeout_s, 10 s by
/// default, for the whole exit).
constexpr double kTeardownDeadlineS = 5.0;

namespace detail {

/// Parses the command line and starts the node (log level, signals); an exit code when it ends here
/// (--help: 0, bad options: 2).
std::optional<int> start(int argc, char** argv, const std::string& about, dds::NodeOptions& options);
/// The --config file (required).
std::unique_ptr<NodeFile> open_config(const dds::NodeOptions& options);
/// Logs "<name>: <what>" and returns code.
int fail(const dds::NodeOptions& options, const std::exception& e, int code);
dds::LockstepOptions lockstep_options(const std::string& role);
/// FILE.metrics.json beside FILE.yaml (nothing for null); throws when it cannot be written.
void write_metrics(const dds::NodeOptions& options, const nlohmann::ordered_json& metrics);

template <class Adapter>
bool subscribes(const Adapter& adapter, std::size_t input) {
  if constexpr (requires { adapter.subscribes(input); }) {
    return adapter.subscribes(input);
  } else {
    return true;
  }
}

/// The adapter's ports on the lockstep: one reader per input type (or none), one writer per output type.
template <class InputPorts, class OutputPorts>
class Wiring;

template <class... Ins, class... Outs>
class Wiring<Inputs<Ins...>, Outputs<Outs...>> {
 public:
  template <class Adapter>
  Wiring(dds::LockstepParticipant& lockstep, const Adapter& adapter) {
    std::size_t i = 0;
    ((std::get<dds::LockstepInput<Ins>*>(readers_) = subscribes(adapter, i++) ? &lockstep.subscribe<Ins>() : nullptr),
     ...);
    ((std::get<dds::Writer<Outs>*>(writers_) = &lockstep.publish<Outs>()), ...);
  }

  Inputs<Ins...> inputs() const {
    return Inputs<Ins...>(std::tuple<const std::vector<Ins>*...>(released<Ins>()...));
  }

  void write(Outputs<Outs...>& out) {
    (write_all<Outs>(out.template get<Outs>()), ...);
    out.clear();
  }

 private:
  template <class T>
  const std::vector<T>* released() const {
    const auto* reader = std::get<dds::LockstepInput<T>*>(readers_);
    return reader ? &reader->samples() : nullptr;
  }
  template <class T>
  void write_all(std::vector<T>& samples) {
    auto* writer = std::get<dds::Writer<T>*>(writers_);
    for (auto& s : samples) writer->write(s);
  }

  std::tuple<dds::LockstepInput<Ins>*...> readers_{};
  std::tuple<dds::Writer<Outs>*...> writers_{};
};

}  // namespace detail

template <class Adapter>
int node_main(int argc, char** argv) {
  dds::NodeOptions options;
  if (const auto code = detail::start(argc, argv, Adapter::kAbout, options)) return *code;
  std::unique_ptr<Adapter> adapter;
  try {
    const auto file = detail::open_config(options);
    auto config = Adapter::read_config(*file);
    file->finish();
    adapter = std::make_unique<Adapter>(std::move(config), options.participant.name);
  } catch (const std::exception& e) {
    return detail::fail(options, e, kBadConfig);
  }
  try {
    // Secured: enabled by lockstep.run, once the wiring's endpoints exist (ParticipantOptions::deferred_enable).
    options.participant.deferred_enable = !options.participant.security_dir.empty();
    dds::Participant participant(options.participant);
    dds::LockstepParticipant lockstep(participant, detail::lockstep_options(Adapter::kRole));
    detail::Wiring<typename Adapter::Inputs, typename Adapter::Outputs> wiring(lockstep, *adapter);
    typename Adapter::Outputs out;
    lockstep.run([&](const dds::StepContext& step) {
      adapter->step(step, wiring.inputs(), out);
      wiring.write(out);
    });
    detail::write_metrics(options, adapter->finish());
    core::arm_exit_deadline(options.participant.name.c_str(), kTeardownDeadlineS, kFinishedTeardownAbandoned);
    return kFinished;
  } catch (const std::exception& e) {
    return detail::fail(options, e, kRunFailed);
  }
}

}  // namespace terrlab::node
