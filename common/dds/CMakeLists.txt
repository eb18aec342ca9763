# common/dds
