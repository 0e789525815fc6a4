# platform/linux: hal/ on Linux (spidev, libgpiod 1.6, termios, SocketCAN, CLOCK_MONOTONIC tick,
# watchdog), the flight recorder and `hins-fw`, the composition of a Linux board. The only
# place besides host_sim/ that includes OS headers; it may use exceptions and the heap at
# start-up (the 100 Hz loop allocates nothing: the firmware is OS-free, the recorder's ring is
# fixed).
find_package(Threads REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(GPIOD REQUIRED IMPORTED_TARGET libgpiod<2)

# The HAL backends: each a small class over one Linux API.
add_library(hins_platform_linux STATIC
  src/can_state_decoder.cpp
  src/cycle_loop.cpp
  src/edge_timestamps.cpp
  src/gpiod_line.cpp
  src/linux_clock.cpp
  src/periodic_tick.cpp
  src/realtime.cpp
  src/socketcan.cpp
  src/spidev.cpp
  src/termios_serial.cpp
  src/watchdog.cpp)
target_include_directories(hins_platform_linux PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(hins_platform_linux PUBLIC hins_hal PRIVATE PkgConfig::GPIOD Threads::Threads)

# The board file, the recorder and hins-fw read and write with host_sim's strict TOML reader
# and its CSV formats (one definition of each), so they need host_sim's libraries.
if(NOT HINS_BUILD_HOST_SIM)
  message(STATUS "platform/linux: hins-fw needs host_sim's config, io and runner libraries: configure with -DHINS_BUILD_HOST_SIM=ON")
  return()
endif()

add_library(hins_platform_board STATIC
  src/board_file.cpp
  src/flight_recorder.cpp)
target_include_directories(hins_platform_board PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(hins_platform_board PUBLIC hins_platform_linux hins_drv_board hins_app hins_calib
  hins_sim_config hins_sim_io hins_sim_runner hins_sim_allocation_counter Threads::Threads)

add_executable(hins-fw src/hins_fw_main.cpp)
target_link_libraries(hins-fw PRIVATE hins_platform_board hins_platform_linux hins_app hins_gnss_driver
  hins_telemetry hins_sim_runner hins_sim_devices hins_sim_gnss_receiver hins_sim_truth hins_sim_turntable
  hins_sim_allocation_counter hins_sim_command_line)
install(TARGETS hins-fw RUNTIME DESTINATION bin)
