# tests/linux_cross: the Linux board presets (aarch64-linux, armhf-linux) cross-built in a nested
# folder, their tests run under qemu-user (run_linux_cross_suite.sh). In the host build only.
#   linux_cross_aarch64_ci    hins-fw, hins-tlm and the CI subset on aarch64 (label cross): .ci/run
#   linux_cross_aarch64_full  everything on aarch64, every test but `long` (label long)
#   linux_cross_armhf_full    the same on 32-bit ARM hard-float (label long)
#   linux_cross_<target>_deb_install  the target's .deb (cpack) installed into a fresh Debian root
#                             made by debootstrap, checked and purged (label long; root, network)
# The direct way, in build/<preset>: `cmake --workflow --preset test-aarch64` (README, "Cross
# builds").
if(CMAKE_CROSSCOMPILING)
  return()
endif()
set(_suite ${CMAKE_CURRENT_SOURCE_DIR}/run_linux_cross_suite.sh)
foreach(target aarch64 armhf)
  if(target STREQUAL "aarch64")
    set(toolchain ${PROJECT_SOURCE_DIR}/toolchain/aarch64-linux-gnu.cmake)
  else()
    set(toolchain ${PROJECT_SOURCE_DIR}/toolchain/arm-linux-gnueabihf.cmake)
  endif()
  add_test(NAME linux_cross_${target}_full
    COMMAND bash ${_suite} ${CMAKE_COMMAND} ${CMAKE_CTEST_COMMAND} ${CMAKE_GENERATOR}
            ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/${target}-full ${toolchain} full)
  set_tests_properties(linux_cross_${target}_full PROPERTIES
    SKIP_RETURN_CODE 77 TIMEOUT 14400 LABELS "cross;long" RUN_SERIAL TRUE)
  add_test(NAME linux_cross_${target}_deb_install
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/deb_install_test.sh ${CMAKE_COMMAND} ${CMAKE_GENERATOR}
            ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/${target}-deb ${toolchain})
  set_tests_properties(linux_cross_${target}_deb_install PROPERTIES
    SKIP_RETURN_CODE 77 TIMEOUT 3600 LABELS "cross;long" RUN_SERIAL TRUE)
endforeach()
add_test(NAME linux_cross_aarch64_ci
  COMMAND bash ${_suite} ${CMAKE_COMMAND} ${CMAKE_CTEST_COMMAND} ${CMAKE_GENERATOR}
          ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/aarch64-ci
          ${PROJECT_SOURCE_DIR}/toolchain/aarch64-linux-gnu.cmake ci)
set_tests_properties(linux_cross_aarch64_ci PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 2400 LABELS cross)
