# libFuzzer targets (configure with the preset "fuzz": clang, -fsanitize=fuzzer-no-link,address,undefined on
# every library, so the fuzzer sees coverage of our code). Run them with `./terrlab fuzz [SECONDS]`.
# Each target is built from the libraries it needs and nothing else; the component config readers come in
# as sources (their libraries would drag in Bullet, Embree and the filters).
set(TERRLAB_FUZZ_LINK -fsanitize=fuzzer,address,undefined)
add_custom_target(fuzzers)

function(terrlab_fuzzer name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  terrlab_executable(${name} SOURCES ${ARG_SOURCES} DEPS ${ARG_DEPS})
  target_link_options(${name} PRIVATE ${TERRLAB_FUZZ_LINK})
  add_dependencies(fuzzers ${name})
endfunction()

# (a) scenario loader: config::Document + the runner's validation (scenario.cc, components.cc and the
# components' section readers).
add_library(terrlab_fuzz_scenario_sources OBJECT
  ${PROJECT_SOURCE_DIR}/scenarios/runner/scenario.cc
  ${PROJECT_SOURCE_DIR}/scenarios/runner/scenario_keys.cc
  ${PROJECT_SOURCE_DIR}/scenarios/runner/components.cc
  ${PROJECT_SOURCE_DIR}/scenarios/runner/external_participants.cc
  ${PROJECT_SOURCE_DIR}/scenarios/runner/security_config.cc
  ${PROJECT_SOURCE_DIR}/scenarios/runner/hosts.cc
  ${PROJECT_SOURCE_DIR}/vehicle_sim/vehicle_config.cc
  ${PROJECT_SOURCE_DIR}/vehicle_sim/vehicle_keys.cc
  ${PROJECT_SOURCE_DIR}/vehicle_sim/lawnmower.cc
  ${PROJECT_SOURCE_DIR}/vehicle_sim/ocean_current.cc
  ${PROJECT_SOURCE_DIR}/vehicle_sim/trajectory_file.cc
  ${PROJECT_SOURCE_DIR}/vehicle_sim/seabed_surface.cc
  ${PROJECT_SOURCE_DIR}/vehicle_sim/land_crossing.cc
  ${PROJECT_SOURCE_DIR}/sensor_sim/sensor_config.cc
  ${PROJECT_SOURCE_DIR}/sensor_sim/sensor_keys.cc
  ${PROJECT_SOURCE_DIR}/ins_bridge/ins_config.cc
  ${PROJECT_SOURCE_DIR}/ins_bridge/ins_keys.cc
  ${PROJECT_SOURCE_DIR}/ins_bridge/imu_errors.cc
  ${PROJECT_SOURCE_DIR}/ins_bridge/depth_formula.cc
  ${PROJECT_SOURCE_DIR}/terrain_nav/estimator_config.cc
  ${PROJECT_SOURCE_DIR}/terrain_nav/estimator_keys.cc)
target_include_directories(terrlab_fuzz_scenario_sources PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_options(terrlab_fuzz_scenario_sources PRIVATE ${TERRLAB_WARNINGS})
target_compile_definitions(terrlab_fuzz_scenario_sources PRIVATE TERRLAB_VEHICLE_SOURCE_DIR="${PROJECT_SOURCE_DIR}/vehicle_sim/vehicles")
target_link_libraries(terrlab_fuzz_scenario_sources PRIVATE terrlab_terrain terrlab_config terrlab_core terrlab_dds Eigen3::Eigen yaml-cpp spdlog::spdlog)
terrlab_fuzzer(scenario_fuzzer SOURCES scenario_fuzzer.cc
  DEPS terrlab_fuzz_scenario_sources terrlab_terrain terrlab_config terrlab_core terrlab_dds yaml-cpp)

# (b) DTM loaders: rasters through GDAL's /vsimem/ (ESRI ASCII grid, GeoTIFF, netCDF) into raster_to_grid,
# and the scattered XYZ reader and gridding.
terrlab_fuzzer(dtm_fuzzer SOURCES dtm_fuzzer.cc DEPS terrlab_terrain GDAL::GDAL)

# (c) the CSV bridge of ins_bridge (external navigation CSV).
terrlab_fuzzer(external_nav_fuzzer SOURCES external_nav_fuzzer.cc
  ${PROJECT_SOURCE_DIR}/ins_bridge/external_nav.cc DEPS terrlab_core Eigen3::Eigen)

# (d) wire samples: CDR bytes of each topic of topics.h through deserialize() and validate().
terrlab_fuzzer(wire_sample_fuzzer SOURCES wire_sample_fuzzer.cc DEPS terrlab_dds)

# The binary seeds (CDR samples, GeoTIFF, netCDF) are made by this tool and committed in corpus/.
terrlab_executable(make_fuzz_seeds SOURCES make_fuzz_seeds.cc DEPS terrlab_dds GDAL::GDAL)
target_link_options(make_fuzz_seeds PRIVATE -fsanitize=address,undefined)
add_dependencies(fuzzers make_fuzz_seeds)
