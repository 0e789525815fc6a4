# The mps2-an500 board (qemu-system-arm -M mps2-an500) and its images.
add_library(hins_m7_mps2 STATIC src/board.cpp)
target_include_directories(hins_m7_mps2 PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(hins_m7_mps2 PUBLIC hins_m7_common hins_hal)
hins_core_target(hins_m7_mps2)

set(HINS_MPS2_LINKER_SCRIPT ${CMAKE_CURRENT_SOURCE_DIR}/mps2_an500.ld CACHE INTERNAL "")

# The whole flight firmware replaying a recorded flight (tests/target).
hins_m7_image(hins-fw-mps2-an500-replay
  SOURCES src/replay_main.cpp
  BOARD hins_m7_mps2
  LIBS hins_app
  LINKER_SCRIPT ${HINS_MPS2_LINKER_SCRIPT})
