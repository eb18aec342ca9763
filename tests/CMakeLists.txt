# Tests mirror the components.
add_subdirectory(common)
add_subdirectory(mcap)
add_subdirectory(terrain)
add_subdirectory(dds)
add_subdirectory(integration)
