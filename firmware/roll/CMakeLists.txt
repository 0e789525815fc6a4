# firmware/roll: roll correction of the autonomous channel from the extrema of the lateral
# accelerometer signals (the seed's patented method, and a refined one on the same inputs).
add_library(hins_roll STATIC
  src/roll_correction_config.cpp
  src/lift_phase.cpp
  src/kinematic_acceleration_estimate.cpp
  src/lateral_history.cpp
  src/roll_extremum_detector.cpp
  src/extremum_fit.cpp
  src/roll_measurement_fuser.cpp
  src/roll_corrector.cpp)
target_include_directories(hins_roll PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(hins_roll PUBLIC hins_sensing hins_nav Eigen3::Eigen)
hins_core_target(hins_roll)
