# host_sim/runner: lockstep runner, scenarios, simulated and recorded flights, logs, summary.
add_library(hins_sim_runner STATIC
  src/alignment_survey.cpp
  src/fusion_consistency.cpp
  src/lockstep_runner.cpp
  src/nav_error_stats.cpp
  src/plots.cpp
  src/recorded_flight.cpp
  src/run_logs.cpp
  src/scenario.cpp
  src/simulated_flight.cpp
  src/summary.cpp
  src/task_cost_model.cpp)
target_include_directories(hins_sim_runner PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_compile_definitions(hins_sim_runner PRIVATE HINS_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/host_sim/scenarios")
target_link_libraries(hins_sim_runner PUBLIC
  hins_app hins_sim_truth hins_sim_sensors hins_sim_turntable hins_sim_devices hins_sim_gnss_receiver hins_gnss_driver hins_sim_telemetry hins_sim_config hins_sim_io hins_sim_common hins_sim_data_dir)
