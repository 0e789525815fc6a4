# firmware/fusion: the corrected channel's loosely coupled GNSS/INS error-state Kalman filter
# (docs/fusion.md). OS-free, fixed-size, double precision.
add_library(hins_fusion STATIC
  src/error_dynamics.cpp
  src/fusion_config.cpp
  src/gnss_ins_filter.cpp
  src/gnss_measurement.cpp
  src/imu_compensation.cpp
  src/nav_history.cpp
  src/ned_offset.cpp
  src/corrected_channel.cpp)
target_include_directories(hins_fusion PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(hins_fusion PUBLIC hins_nav hins_sensing Eigen3::Eigen)
hins_core_target(hins_fusion)
