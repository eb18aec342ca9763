# bench/dds
