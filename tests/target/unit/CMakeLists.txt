# The core's host-free unit suites, compiled unchanged for the Cortex-M7 against the stand-in
# gtest/gtest.h here, linked into one mps2-an500 image (built in the cortex-m7 tree:
# platform/cortex-m7/CMakeLists.txt adds this folder). The suites are the ones that need no
# host (no files, no heap, no host_sim): 13 of the host's files, listed here.
set(_t ${PROJECT_SOURCE_DIR}/tests)
set(HINS_TARGET_UNIT_SUITES
  ${_t}/nav/earth_model_test.cpp
  ${_t}/nav/attitude_test.cpp
  ${_t}/nav/static_alignment_test.cpp
  ${_t}/nav/increment_compensation_test.cpp
  ${_t}/nav/altitude_aiding_loop_test.cpp
  ${_t}/sensing/sample_timeline_test.cpp
  ${_t}/sensing/watermark_edge_index_test.cpp
  ${_t}/sensing/chip_front_end_test.cpp
  ${_t}/roll/kinematic_acceleration_estimate_test.cpp
  ${_t}/fusion/kalman_core_test.cpp
  ${_t}/fusion/nav_history_test.cpp
  ${_t}/fusion/error_model_test.cpp
  ${_t}/fusion/fusion_config_test.cpp)
hins_m7_image(hins-target-unit-tests
  SOURCES unit_main.cpp ${HINS_TARGET_UNIT_SUITES}
  BOARD hins_m7_mps2
  LIBS hins_app
  LINKER_SCRIPT ${HINS_MPS2_LINKER_SCRIPT})
target_include_directories(hins-target-unit-tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${_t}/nav)
# M_PI (POSIX) in some suites: glibc shows it to g++ by default, newlib with _DEFAULT_SOURCE.
target_compile_definitions(hins-target-unit-tests PRIVATE _DEFAULT_SOURCE)

# The stand-in's own check: an image of four tests, two of which must fail (exit status 2).
hins_m7_image(hins-target-unit-stand-in-check
  SOURCES unit_main.cpp stand_in_self_test.cpp
  BOARD hins_m7_mps2
  LIBS hins_hal
  LINKER_SCRIPT ${HINS_MPS2_LINKER_SCRIPT})
target_include_directories(hins-target-unit-stand-in-check PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
