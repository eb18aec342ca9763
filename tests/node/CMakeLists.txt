# tests/node: the skeleton every node shares (common/node) and the VehicleTruth mapping, without DDS.
terrlab_test(node_file_test SOURCES node_file_test.cc DEPS terrlab_node_ports LABELS node)
terrlab_test(node_ports_test SOURCES ports_test.cc DEPS terrlab_node_ports LABELS node)
terrlab_test(truth_message_test SOURCES truth_message_test.cc DEPS terrlab_node_ports LABELS node)
