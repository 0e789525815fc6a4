# tests/telemetry: the CAN frames and their DBC contract (firmware/telemetry), and the host side
# that reads them (host_sim/telemetry, hins-tlm).
hins_add_test(telemetry_frames_test
  SOURCES frame_codec_test.cpp frame_encoders_test.cpp
  LIBS hins_telemetry)
hins_add_test(telemetry_schedule_test
  SOURCES bus_load_test.cpp telemetry_scheduler_test.cpp command_gate_test.cpp
  LIBS hins_telemetry hins_test_allocation_counter)
# Ground commands serviced by the firmware app (the hook in FirmwareApp::telemetry()), and
# hins-tlm's side of them, end to end on the simulated bus.
hins_add_test(telemetry_app_commands_test
  SOURCES app_commands_test.cpp tlm_commands_test.cpp
  LIBS hins_app hins_sim_telemetry hins_sim_io hins_test_allocation_counter hins_test_launcher)
hins_add_test(tlm_test
  SOURCES candump_test.cpp telemetry_monitor_test.cpp tlm_cli_test.cpp dbc_contract_test.cpp
  LIBS hins_sim_telemetry hins_sim_io)

# Encoder <-> DBC agreement through an independent DBC parser: the npm package candied, pinned
# in dbc_check/package-lock.json (the one test-only dependency from outside Debian). Skipped
# (exit 77) only when node or npm is missing.
find_package(nlohmann_json 3.10 REQUIRED)
add_executable(telemetry_dbc_vectors dbc_vectors.cpp)
target_link_libraries(telemetry_dbc_vectors PRIVATE hins_telemetry nlohmann_json::nlohmann_json)
hins_host_command(_dbc_vectors telemetry_dbc_vectors)
add_test(NAME TelemetryDbcAgreement
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/dbc_check/run_dbc_check.sh
          ${CMAKE_CURRENT_SOURCE_DIR}/dbc_check ${CMAKE_CURRENT_BINARY_DIR}/dbc_check
          ${_dbc_vectors} ${PROJECT_SOURCE_DIR}/docs/telemetry/hins.dbc)
set_tests_properties(TelemetryDbcAgreement PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300)
