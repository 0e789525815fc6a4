# tests/: GoogleTest suites mirroring the source tree. Slow suites carry the label `long`
# (run with `ctest --preset long`); everything else runs in the README's test command.
find_package(GTest REQUIRED)
find_package(benchmark REQUIRED)
include(GoogleTest)

# hins_add_test(NAME SOURCES a.cpp ... LIBS lib ... [LABELS long ...] [TIMEOUT s])
function(hins_add_test name)
  cmake_parse_arguments(T "" "TIMEOUT" "SOURCES;LIBS;LABELS" ${ARGN})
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

foreach(part support sched nav sensing abins roll fusion modes calib telemetry app drivers host_sim platform integration cross)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt)
    add_subdirectory(${part})
  endif()
endforeach()
