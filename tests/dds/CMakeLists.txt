# tests/dds
