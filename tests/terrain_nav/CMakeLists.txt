# tests/terrain_nav: one GoogleTest executable per unit; nav_sim simulates pings from a truth Grid
# (ray-traced against the truth, noise from RandomStream) so the tests need no sensor_sim.
terrlab_library(terrlab_nav_test_sim SOURCES nav_sim.cc DEPS terrlab_nav terrlab_terrain)
# nav_sim's runs as messages (the adapter test and nav_feeder).
terrlab_library(terrlab_nav_sim_messages SOURCES sim_messages.cc DEPS terrlab_nav_test_sim terrlab_msgs)
terrlab_test(terrain_nav_meas_test SOURCES meas_test.cc DEPS terrlab_nav LABELS terrain_nav)
terrlab_test(terrain_nav_drift_convolution_test SOURCES drift_convolution_test.cc DEPS terrlab_nav LABELS terrain_nav)
terrlab_test(terrain_nav_estimator_contract_test SOURCES estimator_contract_test.cc DEPS terrlab_nav_test_sim LABELS terrain_nav)
terrlab_test(terrain_nav_pmf_likelihood_test SOURCES pmf_likelihood_test.cc DEPS terrlab_nav_test_sim LABELS terrain_nav)
terrlab_test(terrain_nav_tercom_test SOURCES tercom_test.cc DEPS terrlab_nav_test_sim LABELS terrain_nav)
terrlab_test(terrain_nav_decimation_test SOURCES decimation_test.cc DEPS terrlab_nav_test_sim LABELS terrain_nav)
terrlab_test(terrain_nav_estimator_config_test SOURCES estimator_config_test.cc DEPS terrlab_nav LABELS terrain_nav)
terrlab_test(terrain_nav_ziggurat_normal_test SOURCES ziggurat_normal_test.cc DEPS terrlab_nav LABELS terrain_nav)
terrlab_test(terrain_nav_dtm_gradient_noise_test SOURCES dtm_gradient_noise_test.cc DEPS terrlab_nav LABELS terrain_nav)
terrlab_test(terrain_nav_pcrb_test SOURCES pcrb_test.cc DEPS terrlab_nav_test_sim LABELS terrain_nav)
terrlab_test(terrain_nav_nees_monte_carlo_test SOURCES nees_monte_carlo_test.cc DEPS terrlab_nav_test_sim LABELS terrain_nav slow TIMEOUT 120)
# The decimated PMF and PF must also be consistent on two other relief realisations.
foreach(relief 8 9)
  add_test(NAME NeesMonteCarlo.PmfAndPfOnRelief${relief}
           COMMAND terrain_nav_nees_monte_carlo_test --gtest_filter=NeesMonteCarlo.P*WithDecimationIsConsistent)
  set_tests_properties(NeesMonteCarlo.PmfAndPfOnRelief${relief} PROPERTIES
                       ENVIRONMENT TERRLAB_NAV_SIM_TERRAIN_SEED=${relief} LABELS "terrain_nav;slow" TIMEOUT 120)
endforeach()

# The node end to end (needs the terrlab runner and the DDS runtime).
terrlab_executable(nav_feeder SOURCES nav_feeder.cc DEPS terrlab_nav_sim_messages terrlab_dds CLI11::CLI11 spdlog::spdlog)
if(TARGET terrlab_test_command AND TARGET terrain_nav)
  terrlab_test(terrain_nav_node_test SOURCES node_test.cc DEPS terrlab_test_command LABELS terrain_nav integration TIMEOUT 300)
  add_dependencies(terrain_nav_node_test terrlab terrain_nav nav_feeder)
endif()
terrlab_test(terrain_nav_information_increment_test SOURCES information_increment_test.cc DEPS terrlab_nav LABELS terrain_nav)
terrlab_test(terrain_nav_multimodality_test SOURCES multimodality_test.cc DEPS terrlab_nav LABELS terrain_nav)
terrlab_test(terrain_nav_closed_loop_coupling_test SOURCES closed_loop_coupling_test.cc DEPS terrlab_nav terrlab_ins LABELS terrain_nav)
# The beam model against sensor_sim's own detections (the sensor it models).
terrlab_test(terrain_nav_beam_model_test SOURCES beam_model_test.cc DEPS terrlab_nav_test_sim terrlab_sensor LABELS terrain_nav)
# The node's step logic and adapter without DDS (terrain_nav/node/ping_fusion.h, nav_adapter.h).
terrlab_test(terrain_nav_nav_interpolation_test SOURCES nav_interpolation_test.cc DEPS terrlab_nav LABELS terrain_nav)
terrlab_test(terrain_nav_ping_fusion_test SOURCES ping_fusion_test.cc DEPS terrlab_nav_node terrlab_nav_test_sim LABELS terrain_nav)
terrlab_test(terrain_nav_nav_adapter_test SOURCES nav_adapter_test.cc DEPS terrlab_nav_node terrlab_nav_sim_messages LABELS terrain_nav)
