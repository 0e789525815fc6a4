# tests/target: the Cortex-M7 images under qemu-system-arm -M mps2-an500 (docs/cortex-m7.md).
# Host side: the flight pre-conversion tool; the tests configure and build the cortex-m7
# preset in a nested folder and run its images.
add_executable(hins-m7-pack-flight pack_recorded_flight.cpp)
target_include_directories(hins-m7-pack-flight PRIVATE ${PROJECT_SOURCE_DIR}/platform/cortex-m7/mps2-an500/include)
target_link_libraries(hins-m7-pack-flight PRIVATE hins_sim_runner)
