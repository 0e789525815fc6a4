# Linux board, cross-compiled with Debian's arm-linux-gnueabihf toolchain (g++-arm-linux-gnueabihf);
# tests run under qemu-arm (qemu-user-static). See linux-cross-common.cmake.
set(CMAKE_SYSTEM_PROCESSOR arm)
set(HINS_CROSS_TRIPLET arm-linux-gnueabihf)
set(HINS_QEMU_NAME qemu-arm)
include(${CMAKE_CURRENT_LIST_DIR}/linux-cross-common.cmake)
