# firmware/nav: the strapdown navigation core (WGS-84 Earth model, attitude algebra, coning and
# sculling compensation, the 100 Hz mechanization, static levelling). OS-free, double precision.
add_library(hins_nav STATIC
  src/earth_model.cpp
  src/attitude.cpp
  src/increment_compensation.cpp
  src/strapdown.cpp
  src/static_alignment.cpp
  src/altitude_aiding_loop.cpp)
target_include_directories(hins_nav PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(hins_nav PUBLIC hins_sensing Eigen3::Eigen)
hins_core_target(hins_nav)
