# host_sim/turntable: the three-axis turntable calibration rig in simulation (motion programs,
# the table's kinematics and encoders, the module's and IMU's true errors, chip temperature),
# turntable logs, calibration runs through firmware/calib, the calibration file, the Table 1
# study, the `hins-sim calibrate` subcommand, and the ABINS rate error of a flight on a calibrated
# or nominal geometry (docs/calibration.md).
add_library(hins_sim_turntable STATIC
  src/calibrate_command.cpp
  src/calibration_file.cpp
  src/calibration_session.cpp
  src/flight_rate_error.cpp
  src/gimbal_truth_kinematics.cpp
  src/motion_program.cpp
  src/table1_study.cpp
  src/turntable_log.cpp
  src/turntable_reference.cpp
  src/turntable_setup.cpp
  src/turntable_simulator.cpp)
target_include_directories(hins_sim_turntable PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_compile_definitions(hins_sim_turntable PRIVATE HINS_PROGRAM_DIR="${CMAKE_CURRENT_SOURCE_DIR}/programs")
target_link_libraries(hins_sim_turntable PUBLIC
  hins_calib hins_abins hins_sim_sensors hins_sim_truth hins_sim_config hins_sim_io hins_sim_command_line hins_sim_data_dir)
