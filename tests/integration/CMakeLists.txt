hins_add_test(integration_seed_flight_accuracy_test SOURCES seed_flight_accuracy_test.cpp LIBS hins_sim_cli TIMEOUT 1200)
hins_add_test(integration_device_path_test SOURCES device_path_test.cpp LIBS hins_sim_cli TIMEOUT 600)
hins_add_test(integration_telemetry_roundtrip_test SOURCES telemetry_roundtrip_test.cpp LIBS hins_sim_cli)
target_compile_definitions(integration_telemetry_roundtrip_test PRIVATE HINS_TLM_EXE="$<TARGET_FILE:hins-tlm>")
add_dependencies(integration_telemetry_roundtrip_test hins-tlm)
hins_add_test(integration_two_channels_seed_test SOURCES two_channels_seed_test.cpp LIBS hins_sim_cli TIMEOUT 600)
hins_add_test(integration_aircraft_fusion_monte_carlo_test SOURCES aircraft_fusion_monte_carlo_test.cpp LIBS hins_sim_cli LABELS long TIMEOUT 7200)
hins_add_test(integration_roll_correction_flight_test SOURCES roll_correction_flight_test.cpp LIBS hins_sim_cli TIMEOUT 300)
# The Monte-Carlo of issue 6 (20 seeded seed flights per method through hins-sim; 102 s on the 2
# cores here): prints the table of docs/roll-correction.md and fails if a roll target it meets is
# missed. In the CI suite since issue 23.
add_test(NAME RollMonteCarloSeed.TwentyRunsBothMethods
         COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/host_sim/tools/roll_monte_carlo.py --runs 20 --check
                 --sim $<TARGET_FILE:hins-sim> --work ${CMAKE_CURRENT_BINARY_DIR}/roll_monte_carlo)
set_tests_properties(RollMonteCarloSeed.TwentyRunsBothMethods PROPERTIES TIMEOUT 3600)
hins_add_test(integration_roll_saturated_channel_flight_test SOURCES roll_saturated_channel_flight_test.cpp LIBS hins_sim_cli TIMEOUT 300)
hins_add_test(integration_roll_tilted_lift_flight_test SOURCES roll_tilted_lift_flight_test.cpp LIBS hins_sim_cli TIMEOUT 300)
hins_add_test(integration_missed_ticks_flight_test SOURCES missed_ticks_flight_test.cpp LIBS hins_sim_cli TIMEOUT 900)
