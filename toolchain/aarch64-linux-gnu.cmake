# Linux board, cross-compiled with Debian's aarch64-linux-gnu toolchain (g++-aarch64-linux-gnu);
# tests run under qemu-aarch64 (qemu-user-static). See linux-cross-common.cmake.
set(CMAKE_SYSTEM_PROCESSOR aarch64)
set(HINS_CROSS_TRIPLET aarch64-linux-gnu)
set(HINS_QEMU_NAME qemu-aarch64)
include(${CMAKE_CURRENT_LIST_DIR}/linux-cross-common.cmake)
