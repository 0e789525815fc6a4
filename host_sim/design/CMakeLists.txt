# host_sim/design: `hins-sim design`, the ABINS error model of the seed (eqs. 7-10, Figs. 4-5)
# as numbers, plots and a Monte-Carlo check that runs the firmware's estimator.
add_library(hins_sim_design STATIC
  src/abins_error_bounds.cpp
  src/accelerometer_chips.cpp
  src/rigid_motion_sample.cpp
  src/abins_monte_carlo.cpp
  src/design_plots.cpp
  src/design_command.cpp)
target_include_directories(hins_sim_design PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(hins_sim_design PUBLIC
  hins_abins hins_sim_sensors hins_sim_truth hins_sim_config hins_sim_io hins_sim_command_line nlohmann_json::nlohmann_json Eigen3::Eigen)
