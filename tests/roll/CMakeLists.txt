# Tests of firmware/roll: the detector and the sub-sample fit on exact synthetic signals, the
# corrector in closed loop (robustness), and the Monte-Carlo of the seed flight through the
# simulator's truth and sensor models with the strapdown as the autonomous channel.
hins_add_test(roll_extremum_detector_test SOURCES roll_extremum_detector_test.cpp LIBS hins_roll hins_sim_sensors)
hins_add_test(roll_extremum_fit_test SOURCES roll_extremum_fit_test.cpp LIBS hins_roll)
hins_add_test(roll_seed_flight_test SOURCES roll_seed_flight_test.cpp seed_flight_harness.cpp
  LIBS hins_roll hins_sim_sensors hins_sim_truth)
hins_add_test(roll_corrector_test SOURCES roll_corrector_test.cpp LIBS hins_roll hins_test_allocation_counter)
hins_add_test(roll_kinematic_acceleration_estimate_test SOURCES kinematic_acceleration_estimate_test.cpp LIBS hins_roll)
hins_add_test(roll_measurement_fuser_test SOURCES roll_measurement_fuser_test.cpp LIBS hins_roll)
hins_add_test(roll_monte_carlo_long_test SOURCES roll_monte_carlo_long_test.cpp seed_flight_harness.cpp
  LIBS hins_roll hins_sim_sensors hins_sim_truth LABELS long TIMEOUT 3600)
