# terrain_nav: the TerrLab algorithms behind one interface (pure core, no DDS) and the node.
find_package(Boost 1.74 REQUIRED)  # header-only Boost.Math: the health check's chi-square quantiles
terrlab_library(terrlab_nav
  SOURCES
    meas.cc
    nav_interpolation.cc
    beam_model.cc
    estimator_config.cc
    estimator_keys.cc
    estimator.cc
    make_estimator.cc
    pmf_likelihood.cc
    drift_convolution.cc
    point_mass_grid.cc
    pmf_2d.cc
    pmf_2d_adaptive.cc
    pmf_3d.cc
    tercom.cc
    dtm_gradient_noise.cc
    particle_filter.cc
    ziggurat_normal.cc
    decimation.cc
    batch_processor.cc
    terrain_navigator.cc
    ping_intake.cc
    information_increment.cc
    multimodality.cc
    pcrb.cc
  DEPS
    Eigen3::Eigen
    terrlab_core
    terrlab_config
    terrlab_terrain
    Boost::headers
)

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/node/CMakeLists.txt)
  add_subdirectory(node)
endif()
