# firmware/abins: the nine-accelerometer estimator (seed eqs. 2-5) and the hybrid gyro/ABINS
# switch of the spin-axis rate. OS-free, allocation-free, no exceptions.
add_library(hins_abins STATIC
  src/abins_check.cpp
  src/abins_geometry.cpp
  src/abins_calibration.cpp
  src/calibration_intake.cpp
  src/squared_rates.cpp
  src/angular_acceleration.cpp
  src/sign_resolver.cpp
  src/abins_estimator.cpp
  src/hybrid_rate_switch.cpp)
target_include_directories(hins_abins PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
# hins_calib: the turntable calibration struct the intake takes (calibration_intake.hpp).
target_link_libraries(hins_abins PUBLIC hins_sensing hins_calib Eigen3::Eigen)
hins_core_target(hins_abins)
