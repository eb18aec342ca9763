/// sensor_sim: the bathymetric sensor simulator node (node/sensor_adapter.h).
///   sensor_sim --name N --domain D --config FILE.yaml [--transport shm|udp] [--qos FILE.xml]
/// The options, the config file, the participant and the exit codes: common/node/node_main.h.
#include "common/node/node_main.h"
#include "sensor_sim/node/sensor_adapter.h"

int main(int argc, char** argv) { return terrlab::node::node_main<terrlab::sensor::SensorAdapter>(argc, argv); }
