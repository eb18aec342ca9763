/// vehicle_sim: the lockstep participant that owns the true motion of the vehicle (node/vehicle_adapter.h).
///   vehicle_sim --name N --domain D --config FILE.yaml [--transport shm|udp] [--qos FILE.xml]
/// The options, the config file, the participant, the exit codes and FILE.metrics.json: common/node/node_main.h.
#include "common/node/node_main.h"
#include "vehicle_sim/node/vehicle_adapter.h"

int main(int argc, char** argv) { return terrlab::node::node_main<terrlab::vehicle::VehicleAdapter>(argc, argv); }
