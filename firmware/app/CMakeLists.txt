# firmware/app: the one composition root (task table, channels, ports).
add_library(hins_app STATIC src/firmware_app.cpp src/firmware_config.cpp src/autonomous_roll_correction.cpp)
target_include_directories(hins_app PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(hins_app PUBLIC hins_hal hins_sensing hins_sched hins_nav hins_abins hins_fusion hins_modes hins_roll hins_drv_board hins_telemetry Eigen3::Eigen)
hins_core_target(hins_app)
# Telemetry's firmware version is the build's (project(VERSION) in the root CMakeLists.txt).
target_compile_definitions(hins_app PRIVATE HINS_VERSION_MAJOR=${PROJECT_VERSION_MAJOR}
  HINS_VERSION_MINOR=${PROJECT_VERSION_MINOR} HINS_VERSION_PATCH=${PROJECT_VERSION_PATCH})
