# Examples for connecting real equipment (docs/DDS_CONTRACT.md, "Connecting real equipment").
terrlab_executable(example_dvl_publisher SOURCES example_dvl_publisher.cc DEPS terrlab_dds CLI11::CLI11 spdlog::spdlog)
