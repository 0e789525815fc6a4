# tests/cross: the OS-free core must keep building for the bare-metal Cortex-M7 target.
# A full configure + build in a nested folder: labelled `cross` so it can be run or left out
# on its own (ctest -L cross / -LE cross).
add_test(NAME firmware_builds_for_cortex_m7
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/build_core_for_cortex_m7.sh
          ${CMAKE_COMMAND} ${CMAKE_GENERATOR} ${PROJECT_SOURCE_DIR}
          ${CMAKE_CURRENT_BINARY_DIR}/cortex-m7-build)
# It is also the fixture that builds the images tests/target runs (cortex_m7_images).
set_tests_properties(firmware_builds_for_cortex_m7 PROPERTIES
  SKIP_RETURN_CODE 77 TIMEOUT 1200 LABELS cross FIXTURES_SETUP cortex_m7_images)

# tests/target: the Cortex-M7 images run under qemu-system-arm (its own CMakeLists.txt).
add_subdirectory(${PROJECT_SOURCE_DIR}/tests/target ${CMAKE_BINARY_DIR}/tests/target)
