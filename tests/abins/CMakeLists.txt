# Tests of firmware/abins. Inputs are closed-form motions sampled through eq. (1)
# (hins_sim_design's sample_motion) or the truth generator and sensor models.
hins_add_test(abins_geometry_test SOURCES abins_geometry_test.cpp LIBS hins_abins hins_sim_sensors)
hins_add_test(abins_equations_test SOURCES abins_equations_test.cpp LIBS hins_abins hins_sim_design)
hins_add_test(abins_estimator_test SOURCES abins_estimator_test.cpp LIBS hins_abins hins_sim_design hins_test_allocation_counter)
hins_add_test(abins_hybrid_rate_switch_test SOURCES hybrid_rate_switch_test.cpp
  LIBS hins_abins hins_sim_design hins_sim_sensors hins_sim_truth hins_test_allocation_counter)
hins_add_test(abins_calibration_intake_test SOURCES calibration_intake_test.cpp LIBS hins_abins hins_sim_design)

hins_add_benchmark(abins_bench SOURCES abins_bench.cpp LIBS hins_abins hins_sim_design)
# The rate-error-vs-spin-rate report (prints a table; not a test, not a timing).
add_executable(abins_rate_error_report abins_rate_error_report.cpp)
target_link_libraries(abins_rate_error_report PRIVATE hins_abins hins_sim_design hins_sim_sensors)
