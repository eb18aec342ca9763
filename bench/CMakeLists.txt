# Google Benchmark executables (not run by ctest); figures go into docs/PERFORMANCE.md's performance table.
add_subdirectory(terrain)
add_subdirectory(dds)
add_subdirectory(runner)
foreach(component ${TERRLAB_COMPONENTS})
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${component}/CMakeLists.txt)
    add_subdirectory(${component})
  endif()
endforeach()
