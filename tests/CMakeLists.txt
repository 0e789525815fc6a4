# tests/: GoogleTest suites mirroring the source tree. Slow suites carry the label `long`
# (run with `ctest --preset long`); everything else runs in the README's test command.
find_package(GTest REQUIRED)
find_package(benchmark REQUIRED)
include(GoogleTest)

# The test executables a Linux board's cross build runs under qemu-user in .ci/run (label
# cross_ci, target hins_cross_ci; tests/linux_cross): the OS-free core's arithmetic, packing and
# scheduling on the target's ABI, hins-tlm's library and platform/linux with hins-fw, cheap
# enough for qemu (about 30x slower than the host). The whole cross suite: label long (README, "Cross builds").
set(HINS_CROSS_CI_TESTS
  nav_attitude_test nav_earth_model_test nav_strapdown_test nav_static_alignment_test
  sched_cyclic_executive_test sched_table_check_test
  telemetry_frames_test telemetry_schedule_test tlm_test
  fusion_kalman_core_test fusion_error_model_test
  sensing_sample_timeline_test sensing_watermark_edge_index_test
  drivers_icm42688_test drivers_adxl35x_test
  modes_flight_mode_test abins_equations_test roll_extremum_fit_test
  support_allocation_counter_test
  platform_linux_backends_test platform_linux_recorder_test platform_linux_hins_fw_test)

# hins_add_test(NAME SOURCES a.cpp ... LIBS lib ... [LABELS long ...] [TIMEOUT s])
function(hins_add_test name)
  cmake_parse_arguments(T "" "TIMEOUT" "SOURCES;LIBS;LABELS" ${ARGN})
  if(name IN_LIST HINS_CROSS_CI_TESTS)
    list(APPEND T_LABELS cross_ci)
  endif()
  # Under qemu-user a test takes about 30x its host time: a cross build gives 20x the timeout.
  if(CMAKE_CROSSCOMPILING AND T_TIMEOUT)
    math(EXPR T_TIMEOUT "${T_TIMEOUT} * 20")
  endif()
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} hins_test_scratch GTest::gmock GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    HINS_SOURCE_DIR="${PROJECT_SOURCE_DIR}" HINS_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data")
  set(props "")
  if(T_LABELS)
    list(APPEND props LABELS "${T_LABELS}")
  endif()
  if(T_TIMEOUT)
    list(APPEND props TIMEOUT ${T_TIMEOUT})
  endif()
  gtest_discover_tests(${name} DISCOVERY_MODE PRE_TEST PROPERTIES ${props})
endfunction()

# hins_add_benchmark(NAME SOURCES ... LIBS ...): Google Benchmark binaries (not run by ctest).
function(hins_add_benchmark name)
  cmake_parse_arguments(B "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${B_SOURCES})
  target_link_libraries(${name} PRIVATE ${B_LIBS} benchmark::benchmark benchmark::benchmark_main)
endfunction()

# hins_host_command(OUT target): a command line the host's shell can start `target` with: its
# file on a native build; in a cross build a wrapper script that runs it under the
# CMAKE_CROSSCOMPILING_EMULATOR (qemu-user, toolchain/linux-cross-common.cmake), because the
# host cannot exec a target binary (no binfmt needed).
function(hins_host_command out target)
  if(CMAKE_CROSSCOMPILING AND CMAKE_CROSSCOMPILING_EMULATOR)
    set(wrapper ${CMAKE_BINARY_DIR}/emulated/${target})
    get_property(done GLOBAL PROPERTY HINS_EMULATED_${target})
    if(NOT done)
      list(JOIN CMAKE_CROSSCOMPILING_EMULATOR "' '" emulator)
      file(GENERATE OUTPUT ${wrapper}
        CONTENT "#!/bin/sh\nexec '${emulator}' '$<TARGET_FILE:${target}>' \"$@\"\n"
        FILE_PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ GROUP_EXECUTE
                         WORLD_READ WORLD_EXECUTE)
      set_property(GLOBAL PROPERTY HINS_EMULATED_${target} TRUE)
    endif()
    set(${out} ${wrapper} PARENT_SCOPE)
  else()
    set(${out} $<TARGET_FILE:${target}> PARENT_SCOPE)
  endif()
endfunction()

foreach(part support sched nav sensing abins roll fusion modes calib telemetry app drivers host_sim platform integration cross linux_cross)
  # The Cortex-M7 checks (tests/cross, tests/target) are host tools and nested builds: the host
  # build runs them, a Linux board's cross build leaves them out.
  if(CMAKE_CROSSCOMPILING AND part STREQUAL "cross")
    continue()
  endif()
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt)
    add_subdirectory(${part})
  endif()
endforeach()

# What the CI subset of a cross build needs: the programs and the subset's executables.
if(CMAKE_CROSSCOMPILING)
  add_custom_target(hins_cross_ci)
  foreach(t hins-fw hins-tlm ${HINS_CROSS_CI_TESTS})
    if(TARGET ${t})
      add_dependencies(hins_cross_ci ${t})
    endif()
  endforeach()
endif()

# Cross builds: a test that starts one of the project's programs through the shell takes its path
# from a definition NAME="$<TARGET_FILE:program>"; each such definition is pointed at the
# program's hins_host_command() wrapper, so those tests run under qemu-user like the rest.
if(CMAKE_CROSSCOMPILING AND CMAKE_CROSSCOMPILING_EMULATOR)
  function(_hins_emulate_program_paths dir)
    get_property(targets DIRECTORY ${dir} PROPERTY BUILDSYSTEM_TARGETS)
    foreach(t IN LISTS targets)
      get_target_property(type ${t} TYPE)
      if(NOT type STREQUAL "EXECUTABLE")
        continue()
      endif()
      get_target_property(defs ${t} COMPILE_DEFINITIONS)
      if(NOT defs)
        continue()
      endif()
      set(new_defs "")
      foreach(d IN LISTS defs)
        if(d MATCHES "^([A-Za-z0-9_]+)=\"\\$<TARGET_FILE:([^>]+)>\"$")
          set(macro ${CMAKE_MATCH_1})
          hins_host_command(cmd ${CMAKE_MATCH_2})
          set(d "${macro}=\"${cmd}\"")
        endif()
        list(APPEND new_defs "${d}")
      endforeach()
      set_property(TARGET ${t} PROPERTY COMPILE_DEFINITIONS "${new_defs}")
    endforeach()
    get_property(subdirs DIRECTORY ${dir} PROPERTY SUBDIRECTORIES)
    foreach(sub IN LISTS subdirs)
      _hins_emulate_program_paths(${sub})
    endforeach()
  endfunction()
  _hins_emulate_program_paths(${CMAKE_CURRENT_SOURCE_DIR})
endif()
