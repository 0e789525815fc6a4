# host_sim/common: host-side utilities shared by hins-sim and the tests.

# hins_sim_allocation_counter: counts heap allocations (replaced operator new/delete and the
# linker-wrapped C allocator). hins-sim counts the firmware loop's allocations with it
# (summary.json heap_allocations_in_loop); the tests' ScopedNoAlloc builds on it. The --wrap
# options travel with the library so every executable linking it counts direct malloc calls.
add_library(hins_sim_allocation_counter STATIC src/allocation_counter.cpp)
target_include_directories(hins_sim_allocation_counter PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_options(hins_sim_allocation_counter INTERFACE
  "LINKER:--wrap=malloc" "LINKER:--wrap=calloc" "LINKER:--wrap=realloc" "LINKER:--wrap=free"
  "LINKER:--wrap=aligned_alloc" "LINKER:--wrap=posix_memalign")

add_library(hins_sim_common INTERFACE)
target_link_libraries(hins_sim_common INTERFACE hins_sim_allocation_counter)

# hins_sim_command_line: the one command-line library of the host executables (CLI11, header-only,
# Debian's libcli11-dev) with the project's exit-status policy (hins/sim/command_line.hpp).
find_package(CLI11 2.1 REQUIRED CONFIG)
add_library(hins_sim_command_line STATIC src/command_line.cpp)
target_include_directories(hins_sim_command_line PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(hins_sim_command_line PUBLIC CLI11::CLI11)

# hins_sim_data_dir: where the shipped scenarios and turntable programs are found
# ($HINS_SCENARIO_DIR / $HINS_PROGRAM_DIR, <prefix>/share/hins beside the executable, the source tree).
add_library(hins_sim_data_dir STATIC src/data_dir.cpp)
target_include_directories(hins_sim_data_dir PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
