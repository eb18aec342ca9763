# common/ builds separate libraries so a pure core drags in nothing it does not use.
add_subdirectory(core)     # terrlab_core: time, frames, WGS84 geodesy, seeded random streams (Eigen)
add_subdirectory(config)   # terrlab_config: YAML loading, --set overrides, validation with file:line
add_subdirectory(mcap)     # terrlab_mcap: MCAP writer and reader
add_subdirectory(process)  # terrlab_process: helper programs from an argv, never through a shell
add_subdirectory(terrain)  # terrlab_terrain: grids, GDAL I/O, synthetic seabeds, Map plug-ins, meshes
add_subdirectory(dds)      # terrlab_dds: Fast DDS runtime, typed reader/writer, lockstep participant
add_subdirectory(node)     # terrlab_node: node_main<Adapter>, every node's main (DDS); terrlab_node_ports: its file and ports
