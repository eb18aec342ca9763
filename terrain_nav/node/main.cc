/// terrain_nav: the lockstep participant that runs ONE configured estimator (node/nav_adapter.h).
///   terrain_nav --name N --domain D --config FILE.yaml [--transport shm|udp] [--qos FILE.xml]
/// The options, the config file, the participant, the exit codes and FILE.metrics.json: common/node/node_main.h.
#include "common/node/node_main.h"
#include "terrain_nav/node/nav_adapter.h"

int main(int argc, char** argv) { return terrlab::node::node_main<terrlab::nav::NavAdapter>(argc, argv); }
