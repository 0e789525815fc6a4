# tests/target: the Cortex-M7 images under qemu-system-arm -M mps2-an500 (docs/cortex-m7.md).
# The images come from the nested cortex-m7 build of tests/cross (firmware_builds_for_cortex_m7,
# the fixture `cortex_m7_images`); the host side here is the flight pre-conversion tool. All
# tests are labelled `cross` and `target`; the 930 s flight also `long`.
add_executable(hins-m7-pack-flight pack_recorded_flight.cpp)
target_include_directories(hins-m7-pack-flight PRIVATE ${PROJECT_SOURCE_DIR}/platform/cortex-m7/mps2-an500/include)
target_link_libraries(hins-m7-pack-flight PRIVATE hins_sim_runner)

set(_m7 ${CMAKE_BINARY_DIR}/tests/cross/cortex-m7-build)
set(_replay ${_m7}/platform/cortex-m7/mps2-an500/hins-fw-mps2-an500-replay.elf)
set(_unit ${_m7}/tests/target/unit/hins-target-unit-tests.elf)
set(_here ${CMAKE_CURRENT_SOURCE_DIR})
set(_work ${CMAKE_CURRENT_BINARY_DIR})

# The core's 13 host-free unit suites (60 tests) on the target; exit status = failed tests.
add_test(NAME target_unit_tests_mps2_an500 COMMAND bash ${_here}/run_qemu.sh ${_unit})
# The gtest stand-in detects failures: its check image has two failing tests of four (exit 2).
add_test(NAME target_unit_stand_in_detects_failures
  COMMAND bash -c "bash '${_here}/run_qemu.sh' '${_m7}/tests/target/unit/hins-target-unit-stand-in-check.elf'; s=$?; [ $s -eq 77 ] && exit 77; [ $s -eq 2 ] || { echo \"exit status $s, expected 2\"; exit 1; }")
# Fault -> record -> watchdog reset -> the record read after the reset; and an unkicked
# watchdog (the cycles stop after 100 of a 3 s flight): NMI recorded, then the reset.
add_test(NAME target_fault_record_and_watchdog_reset
  COMMAND bash ${_here}/run_fault_test.sh ${_replay} ${_work}/fault $<TARGET_FILE:hins-sim> $<TARGET_FILE:hins-m7-pack-flight>)
# The no-heap rule holds at the link: an image calling malloc or operator new fails to link.
add_test(NAME target_heap_use_fails_to_link
  COMMAND bash ${_here}/check_heap_link_fails.sh ${_m7} ${PROJECT_SOURCE_DIR} ${_work}/heap_link)
# Flash <= 256 KiB, static RAM <= 128 KiB, no allocator symbol, 100 Hz stack <= 8 KiB (the
# issue's budgets), no ground tool. Measured (docs/cortex-m7.md): flash 89.0 KiB, RAM 74.0 KiB, stack 6976 B.
add_test(NAME target_budgets_mps2_an500
  COMMAND python3 ${_here}/check_budgets.py --elf ${_replay} --objects ${_m7}
          --root _ZN4hins3app11FirmwareApp9run_cycleERKNS_3hal10TickResultE --caller hins_main
          --interrupt hins_systick_handler --dispatcher _ZN4hins5sched15CyclicExecutive9run_cycleEm
          --task-pattern "FirmwareApp[0-9]+task_")
add_test(NAME target_budgets_unit_image COMMAND python3 ${_here}/check_budgets.py --elf ${_unit} --objects ${_m7})
# The stm32h743 image (not run anywhere): measured flash 117.7 KiB, RAM 100.2 KiB (DTCM), stack 6992 B.
add_test(NAME target_budgets_stm32h743
  COMMAND python3 ${_here}/check_budgets.py --elf ${_m7}/platform/cortex-m7/stm32h743/hins-fw-stm32h743.elf --objects ${_m7}
          --root _ZN4hins3app11FirmwareApp9run_cycleERKNS_3hal10TickResultE --caller hins_main
          --interrupt hins_systick_handler --interrupt hins_exti0 --interrupt hins_exti9_5
          --dispatcher _ZN4hins5sched15CyclicExecutive9run_cycleEm --task-pattern "FirmwareApp[0-9]+task_")

# The recorded seed flight on the target against the host's replay. Bounds: ten times the
# largest differences measured over every cycle (docs/cortex-m7.md, "Nav agreement"; the
# position's 8.4e-10 m is the host CSV's degrees read back, one ulp of latitude). The 1 Hz
# filter update: 467 040 instructions measured, bound 600 000; the worst cycle: 659 960
# measured, the issue's bound 1 000 000.
set(_bounds60 [=[{"corrected":{"pos_m":8.4e-9,"h_m":2.3e-12,"vel_mps":1.2e-12,"att_deg":4.3e-12},"autonomous":{"pos_m":8.4e-9,"h_m":6.8e-12,"vel_mps":5.3e-11,"att_deg":8.5e-10},"selected":{"pos_m":8.4e-9,"h_m":2.3e-12,"vel_mps":1.2e-12,"att_deg":8.5e-10}}]=])
add_test(NAME target_seed_flight_60s
  COMMAND bash ${_here}/run_seed_flight.sh $<TARGET_FILE:hins-sim> $<TARGET_FILE:hins-m7-pack-flight> ${_m7}
          ${PROJECT_SOURCE_DIR} ${_work}/seed60 60 ${_bounds60} 600000)
# 930 s measured: corrected 8.4e-10 m / 2.3e-13 m / 1.1e-11 m/s / 4.7e-12 deg, autonomous
# 1.6e-8 m (at 927 s) / 9.1e-13 m / 5.0e-11 m/s / 8.5e-11 deg, selected as corrected with the
# autonomous attitude.
set(_bounds930 [=[{"corrected":{"pos_m":8.4e-9,"h_m":2.3e-12,"vel_mps":1.1e-10,"att_deg":4.7e-11},"autonomous":{"pos_m":1.6e-7,"h_m":9.1e-12,"vel_mps":5.0e-10,"att_deg":8.5e-10},"selected":{"pos_m":8.4e-9,"h_m":2.3e-12,"vel_mps":1.1e-10,"att_deg":8.5e-10}}]=])
add_test(NAME target_seed_flight_930s
  COMMAND bash ${_here}/run_seed_flight.sh $<TARGET_FILE:hins-sim> $<TARGET_FILE:hins-m7-pack-flight> ${_m7}
          ${PROJECT_SOURCE_DIR} ${_work}/seed930 930 ${_bounds930} 600000)

set_tests_properties(target_unit_tests_mps2_an500 target_unit_stand_in_detects_failures target_fault_record_and_watchdog_reset target_heap_use_fails_to_link
  target_budgets_mps2_an500
  target_budgets_unit_image target_budgets_stm32h743 target_seed_flight_60s target_seed_flight_930s PROPERTIES
  FIXTURES_REQUIRED cortex_m7_images SKIP_RETURN_CODE 77 LABELS "cross;target" TIMEOUT 600)
set_tests_properties(target_seed_flight_930s PROPERTIES LABELS "cross;target;long" TIMEOUT 3600)

# The STM32H743 drivers against their register-level fake, on the host.
hins_add_test(stm32h743_drivers_test SOURCES stm32h743/stm32h743_drivers_test.cpp LIBS hins_hal)
target_include_directories(stm32h743_drivers_test PRIVATE ${PROJECT_SOURCE_DIR}/platform/cortex-m7/stm32h743/include)
