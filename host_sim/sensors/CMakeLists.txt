# host_sim/sensors: sensor error models (triads, redundant block, altimeter, GNSS fixes) that
# turn truth intervals into the firmware's per-cycle samples; docs/sensor-errors.md has the defaults.
add_library(hins_sim_sensors STATIC
  src/altimeter_model.cpp
  src/channel_errors.cpp
  src/config_check.cpp
  src/gauss_markov.cpp
  src/gnss_fix_model.cpp
  src/redundant_block.cpp
  src/redundant_geometry.cpp
  src/sensor_rng.cpp
  src/sensor_suite.cpp
  src/triad_errors.cpp)
target_include_directories(hins_sim_sensors PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
# hins_calib: the axis-tilt convention (calib/axis_tilt.hpp), one for the simulation and the estimator.
target_link_libraries(hins_sim_sensors PUBLIC hins_sensing hins_sim_truth hins_calib Eigen3::Eigen)
