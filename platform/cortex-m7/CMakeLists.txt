# platform/cortex-m7: bare-metal images for Arm Cortex-M7 boards (docs/cortex-m7.md).
#   common/      startup (vector table, reset handler, FPU, .data/.bss, constructors), fault
#                record + watchdog reset, the heap-free runtime, semihosting
#   mps2-an500/  the board qemu-system-arm emulates: CMSDK UART, timer, watchdog, SysTick tick,
#                SLCAN telemetry, the recorded-flight replay image
# Every image is an .elf with its .bin and .hex beside it, and only flight code in it: the
# turntable calibrator and the other ground tools are not linked (--gc-sections and the
# archives pull in only what the image's code reaches; the linker script's ASSERTs refuse an
# image that reaches an allocator).
find_program(HINS_ARM_SIZE arm-none-eabi-size REQUIRED)

add_library(hins_m7_common STATIC common/src/startup.cpp common/src/runtime.cpp common/src/semihosting.cpp
  common/src/systick_tick.cpp)
target_include_directories(hins_m7_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/common/include)
target_link_libraries(hins_m7_common PUBLIC hins_hal)
hins_core_target(hins_m7_common)

# hins_m7_image(NAME BOARD lib SOURCES ... LIBS ... LINKER_SCRIPT file): NAME.elf, NAME.bin,
# NAME.hex. The board's library is linked whole (its vectors and fault hook are referenced by
# no one but the hardware).
function(hins_m7_image name)
  cmake_parse_arguments(I "" "LINKER_SCRIPT;BOARD" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${I_SOURCES})
  set_target_properties(${name} PROPERTIES SUFFIX ".elf" LINK_DEPENDS ${I_LINKER_SCRIPT})
  hins_core_target(${name})
  # The platform's runtime objects must win over newlib's (atexit, abort): linked whole.
  target_link_libraries(${name} PRIVATE ${I_LIBS} -Wl,--whole-archive ${I_BOARD} hins_m7_common -Wl,--no-whole-archive)
  target_link_options(${name} PRIVATE -T${I_LINKER_SCRIPT} -Wl,-Map=$<TARGET_FILE_DIR:${name}>/${name}.map)
  add_custom_command(TARGET ${name} POST_BUILD
    COMMAND ${CMAKE_OBJCOPY} -O binary $<TARGET_FILE:${name}> $<TARGET_FILE_DIR:${name}>/${name}.bin
    COMMAND ${CMAKE_OBJCOPY} -O ihex $<TARGET_FILE:${name}> $<TARGET_FILE_DIR:${name}>/${name}.hex
    COMMAND ${HINS_ARM_SIZE} $<TARGET_FILE:${name}>
    VERBATIM)
endfunction()

add_subdirectory(mps2-an500)
add_subdirectory(stm32h743)

# The target test images (tests/target/unit: the core's unit suites on the target).
if(EXISTS ${PROJECT_SOURCE_DIR}/tests/target/unit/CMakeLists.txt)
  add_subdirectory(${PROJECT_SOURCE_DIR}/tests/target/unit ${CMAKE_BINARY_DIR}/tests/target/unit)
endif()
