# terrlab_dds: the Fast DDS runtime. Only nodes and the runner link it; pure cores never do.
terrlab_library(terrlab_dds
  SOURCES
    participant.cc
    topics.cc
    validate.cc
    endpoints.cc
    lockstep_participant.cc
    lockstep_profile.cc
    coordinator.cc
    busy_watch.cc
    realtime_pacer.cc
    node_options.cc
    domain_lock.cc
    security.cc
    discovery.cc
    recording_walk.cc
  DEPS terrlab_msgs terrlab_core terrlab_mcap fastrtps fastcdr spdlog::spdlog CLI11::CLI11
  PRIVATE_DEPS nlohmann_json::nlohmann_json)
target_compile_definitions(terrlab_dds PRIVATE TERRLAB_QOS_SOURCE_FILE="${CMAKE_CURRENT_SOURCE_DIR}/terrlab_qos.xml")
# The profiles travel with the executables (participant.cc looks beside the executable first).
configure_file(terrlab_qos.xml ${CMAKE_BINARY_DIR}/bin/terrlab_qos.xml COPYONLY)
