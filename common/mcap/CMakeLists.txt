# terrlab_mcap: MCAP (https://mcap.dev/spec) writer and reader for record.mcap and `terrlab replay`.
terrlab_library(terrlab_mcap
  SOURCES
    records.cc
    writer.cc
    reader.cc
  PRIVATE_DEPS ZLIB::ZLIB)
