# Google Benchmark executables (not run by ctest); figures go into the README's performance table.
add_subdirectory(terrain)
add_subdirectory(dds)
