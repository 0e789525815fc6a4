# platform/: the only place besides host_sim/ that knows the OS.
# platform/linux (hal/ on spidev, libgpiod, termios, SocketCAN; the hins-fw main) lands with
# the Linux board issue and is built only when targeting Linux.
if(CMAKE_SYSTEM_NAME STREQUAL "Linux" AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/linux/CMakeLists.txt)
  add_subdirectory(linux)
endif()
# platform/cortex-m7 (startup, boards, images) only when targeting the bare-metal Cortex-M7.
if(HINS_BARE_METAL AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/cortex-m7/CMakeLists.txt)
  add_subdirectory(cortex-m7)
endif()
