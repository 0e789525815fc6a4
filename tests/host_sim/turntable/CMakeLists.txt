# Tests of host_sim/turntable: programs and their bad files, the simulated table (eq. (1) at the
# true geometry, encoders), calibration from the records (exact on noise-free data, σ against
# the scatter over seeds, refusal of an unobservable program), temperature, the log and the
# calibration file round trips, the calibrate command. The Table 1 Monte-Carlo is LABELS long.
hins_add_test(sim_turntable_test
  SOURCES
    calibrate_command_test.cpp
    gimbal_truth_kinematics_test.cpp
    calibration_file_test.cpp
    turntable_calibration_test.cpp
    turntable_log_test.cpp
    turntable_setup_test.cpp
    turntable_simulator_test.cpp
    turntable_thermal_test.cpp
  LIBS hins_sim_turntable hins_test_input_error)
hins_add_test(sim_turntable_table1_test
  SOURCES table1_study_test.cpp
  LIBS hins_sim_turntable
  LABELS long
  TIMEOUT 1200)
# End to end (docs/calibration.md): the module of seed-uncalibrated calibrated, then flown; the
# full flights that give the docs' table run in the CI suite (~15 s).
hins_add_test(sim_calibration_end_to_end_test
  SOURCES calibration_end_to_end_test.cpp
  LIBS hins_sim_turntable hins_sim_cli hins_test_input_error)
# Two whole seed-uncalibrated flights (~15 s on one core): in the CI suite since issue 23.
hins_add_test(sim_calibration_end_to_end_flight_test
  SOURCES calibration_end_to_end_flight_test.cpp
  LIBS hins_sim_turntable hins_sim_cli
  TIMEOUT 600)
# The end-to-end ABINS rate error table of docs/calibration.md (prints it; not a test).
add_executable(calibration_end_to_end_report calibration_end_to_end_report.cpp)
target_link_libraries(calibration_end_to_end_report PRIVATE hins_sim_turntable hins_sim_runner)
