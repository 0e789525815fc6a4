# The stm32h743 board (NUCLEO-H743ZI2) and its flight image. NOT YET RUN ON HARDWARE: the
# drivers are tested on the host against a register-level fake (tests/target/stm32h743).
add_library(hins_m7_stm32h743_drivers INTERFACE)
target_include_directories(hins_m7_stm32h743_drivers INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(hins_m7_stm32h743_drivers INTERFACE hins_hal)

hins_m7_image(hins-fw-stm32h743
  SOURCES src/main.cpp
  LIBS hins_m7_stm32h743_drivers hins_app hins_gnss_driver
  LINKER_SCRIPT ${CMAKE_CURRENT_SOURCE_DIR}/stm32h743.ld)

# `cmake --build build/cortex-m7 --target flash`: writes the image through the NUCLEO's ST-LINK
# with OpenOCD (Debian's openocd; alternatives: st-flash write hins-fw-stm32h743.bin 0x08000000
# from stlink-tools, or dfu-util -a 0 -s 0x08000000:leave -D hins-fw-stm32h743.bin over USB DFU
# with BOOT0 high).
find_program(HINS_OPENOCD openocd)
if(HINS_OPENOCD)
  add_custom_target(flash
    COMMAND ${HINS_OPENOCD} -f board/st_nucleo_h743zi.cfg -c "program $<TARGET_FILE:hins-fw-stm32h743> verify reset exit"
    DEPENDS hins-fw-stm32h743
    COMMENT "openocd: flashing hins-fw-stm32h743 onto the NUCLEO-H743ZI2"
    VERBATIM)
else()
  add_custom_target(flash
    COMMAND ${CMAKE_COMMAND} -E echo "flash: openocd not found (Debian: apt-get install openocd), then reconfigure"
    COMMAND ${CMAKE_COMMAND} -E false
    DEPENDS hins-fw-stm32h743
    VERBATIM)
endif()
