# terrlab_library(NAME SOURCES ... DEPS ...): a static library of ours with the project's warnings
# and the repository root as include root (#include "common/core/sim_time.h").
function(terrlab_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS;PRIVATE_DEPS" ${ARGN})
  add_library(${name} STATIC ${ARG_SOURCES})
  target_include_directories(${name} PUBLIC ${PROJECT_SOURCE_DIR})
  target_compile_options(${name} PRIVATE ${TERRLAB_WARNINGS})
  target_link_libraries(${name} PUBLIC ${ARG_DEPS} PRIVATE ${ARG_PRIVATE_DEPS})
  set_target_properties(${name} PROPERTIES POSITION_INDEPENDENT_CODE ON)
endfunction()

# terrlab_executable(NAME SOURCES ... DEPS ...)
function(terrlab_executable name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_options(${name} PRIVATE ${TERRLAB_WARNINGS})
  target_link_libraries(${name} PRIVATE ${ARG_DEPS})
endfunction()

# terrlab_test(NAME SOURCES ... DEPS ... [LABELS ...] [TIMEOUT s]): one GoogleTest executable per unit,
# registered with ctest test by test.
include(GoogleTest)
function(terrlab_test name)
  cmake_parse_arguments(ARG "SERIAL" "TIMEOUT" "SOURCES;DEPS;LABELS" ${ARGN})
  if(NOT ARG_TIMEOUT)
    set(ARG_TIMEOUT 120)
  endif()
  # SERIAL: no other test runs beside it (ctest RUN_SERIAL).
  set(serial FALSE)
  if(ARG_SERIAL)
    set(serial TRUE)
  endif()
  terrlab_executable(${name} SOURCES ${ARG_SOURCES} DEPS ${ARG_DEPS} GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    TERRLAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    TERRLAB_BINARY_DIR="${CMAKE_BINARY_DIR}"
    TERRLAB_SHARED_DATA_DIR="${PROJECT_SOURCE_DIR}/../shared/data")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60
    PROPERTIES TIMEOUT ${ARG_TIMEOUT} LABELS "${ARG_LABELS}" RUN_SERIAL ${serial})
endfunction()

# terrlab_benchmark(NAME SOURCES ... DEPS ...): a Google Benchmark executable, not run by ctest and not built
# by default (the test command stays fast): `cmake --build build/release --target benchmarks` or `./terrlab bench`.
if(NOT TARGET benchmarks)
  add_custom_target(benchmarks)
endif()
function(terrlab_benchmark name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  terrlab_executable(${name} SOURCES ${ARG_SOURCES} DEPS ${ARG_DEPS} benchmark::benchmark benchmark::benchmark_main)
  set_target_properties(${name} PROPERTIES EXCLUDE_FROM_ALL ON)
  add_dependencies(benchmarks ${name})
  target_compile_definitions(${name} PRIVATE
    TERRLAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    TERRLAB_BINARY_DIR="${CMAKE_BINARY_DIR}"
    TERRLAB_SHARED_DATA_DIR="${PROJECT_SOURCE_DIR}/../shared/data")
endfunction()
