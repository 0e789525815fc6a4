# platform/linux on this machine: the backends (tick, watchdog, serial on a pty, CAN and GPIO
# through their seams), the recorder, and hins-fw itself as a process (board files, missing
# devices, SIGTERM, watchdog kicks, a recorded run replayed by hins-sim byte for byte).
if(NOT TARGET hins-fw)
  return()
endif()
hins_add_test(platform_linux_backends_test SOURCES backends_test.cpp LIBS hins_platform_linux)
hins_add_test(platform_linux_recorder_test SOURCES recorder_test.cpp LIBS hins_platform_board hins_sim_io hins_sim_runner)
hins_add_test(platform_linux_hins_fw_test SOURCES hins_fw_test.cpp
  LIBS hins_sim_io hins_sim_turntable hins_calib TIMEOUT 300)
add_dependencies(platform_linux_hins_fw_test hins-fw hins-sim)
target_compile_definitions(platform_linux_hins_fw_test PRIVATE
  HINS_FW="$<TARGET_FILE:hins-fw>" HINS_SIM="$<TARGET_FILE:hins-sim>"
  HINS_BOARDS_DIR="${PROJECT_SOURCE_DIR}/platform/linux/boards")
