# vehicle_sim: AUV dynamics (Bullet + Fossen/Prestero hydrodynamics), autopilot, guidance (pure core),
# and the lockstep node publishing VehicleTruth (node/).
terrlab_library(terrlab_vehicle
  SOURCES
    vehicle_params.cc
    hydrodynamics.cc
    ocean_current.cc
    seabed_surface.cc
    dynamics.cc
    autopilot.cc
    lawnmower.cc
    los_guidance.cc
    cross_track.cc
    vehicle_config.cc
    vehicle_keys.cc
    vehicle_simulator.cc
    trajectory_file.cc
    land_crossing.cc
  DEPS
    terrlab_core
    terrlab_config
    terrlab_terrain
    Eigen3::Eigen
  PRIVATE_DEPS
    PkgConfig::BULLET64
)
# Vehicle files travel with the executables (the node looks beside itself first, then here).
target_compile_definitions(terrlab_vehicle PRIVATE TERRLAB_VEHICLE_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}/vehicles")
configure_file(vehicles/remus100.yaml ${CMAKE_BINARY_DIR}/bin/vehicles/remus100.yaml COPYONLY)
add_subdirectory(node)
