/// ins_bridge: the lockstep participant that publishes what the vehicle believes (node/ins_adapter.h).
///   ins_bridge --name N --domain D --config FILE.yaml [--transport shm|udp] [--qos FILE.xml]
/// The options, the config file, the participant, the exit codes and FILE.metrics.json: common/node/node_main.h.
#include "common/node/node_main.h"
#include "ins_bridge/node/ins_adapter.h"

int main(int argc, char** argv) { return terrlab::node::node_main<terrlab::ins::InsAdapter>(argc, argv); }
