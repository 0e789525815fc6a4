# Tests of firmware/fusion (suite prefix Fusion...).
set(_flight_libs hins_fusion hins_sim_sensors hins_sim_truth)

hins_add_test(fusion_kalman_core_test SOURCES kalman_core_test.cpp LIBS hins_fusion)
hins_add_test(fusion_error_model_test SOURCES error_model_test.cpp LIBS hins_fusion)
hins_add_test(fusion_nav_history_test SOURCES nav_history_test.cpp LIBS hins_fusion)
hins_add_test(fusion_config_test SOURCES fusion_config_test.cpp LIBS hins_fusion)
hins_add_test(fusion_filter_contract_test SOURCES filter_contract_test.cpp LIBS hins_fusion)
hins_add_test(fusion_filter_flight_test SOURCES filter_flight_test.cpp LIBS ${_flight_libs})
# The filter-consistency Monte-Carlo (~20 s on one core): in the CI suite since issue 23.
hins_add_test(fusion_consistency_mc_test SOURCES consistency_monte_carlo_test.cpp LIBS ${_flight_libs}
  TIMEOUT 1200)
hins_add_test(fusion_no_alloc_test SOURCES no_alloc_test.cpp LIBS hins_fusion hins_test_allocation_counter)

# The covariance over a long spinning cruise: 30 min in the normal suite, 24 h with the label long.
hins_add_test(fusion_covariance_test SOURCES covariance_long_run_test.cpp LIBS hins_fusion)
target_compile_definitions(fusion_covariance_test PRIVATE HINS_COVARIANCE_RUN_MINUTES=30)
hins_add_test(fusion_covariance_24h_test SOURCES covariance_long_run_test.cpp LIBS hins_fusion LABELS long TIMEOUT 1200)
target_compile_definitions(fusion_covariance_24h_test PRIVATE HINS_COVARIANCE_RUN_MINUTES=1440)

hins_add_benchmark(fusion_bench SOURCES fusion_bench.cpp LIBS hins_fusion)
