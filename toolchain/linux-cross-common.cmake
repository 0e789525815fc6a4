# Shared part of the Linux board toolchain files (aarch64-linux-gnu.cmake,
# arm-linux-gnueabihf.cmake). Expects HINS_CROSS_TRIPLET and HINS_QEMU_NAME set by the caller.
#
# Target libraries (zlib, toml++, libgpiod, libstdc++, GoogleTest) come from Debian multiarch
# packages (<package>:arm64 / :armhf, installed by toolchain/setup.sh) under /usr/lib/<triplet>;
# the compiler links the C library of its own sysroot /usr/<triplet>.
set(CMAKE_SYSTEM_NAME Linux)
set(CMAKE_C_COMPILER ${HINS_CROSS_TRIPLET}-gcc)
set(CMAKE_CXX_COMPILER ${HINS_CROSS_TRIPLET}-g++)
set(CMAKE_LIBRARY_ARCHITECTURE ${HINS_CROSS_TRIPLET})
# "/" lets find_library() see the multiarch folders /usr/lib/<triplet>; with
# CMAKE_LIBRARY_ARCHITECTURE set those are searched before any other, and ONLY keeps the host's
# libraries (under /usr/lib/x86_64-linux-gnu) out of reach.
set(CMAKE_FIND_ROOT_PATH /usr/${HINS_CROSS_TRIPLET} /)
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
# Eigen, nlohmann-json and toml++'s headers are architecture-independent: the host's serve.
set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE BOTH)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE BOTH)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
# pkg-config answers for the target, not the host.
set(ENV{PKG_CONFIG_LIBDIR} "/usr/lib/${HINS_CROSS_TRIPLET}/pkgconfig:/usr/share/pkgconfig")
set(ENV{PKG_CONFIG_PATH} "")

# Cross-built executables (the tests, and what they start) run under qemu-user; no binfmt
# registration is needed. The target's loader (/lib/ld-linux-<arch>.so.*) and its libraries are
# the multiarch libc6:<arch> and friends, so qemu needs no -L: `-L /usr/<triplet>` would pair
# the cross toolchain's loader with the multiarch libc.so.6 of another build, and threaded
# programs then hang at exit or when a thread waits on another.
if(NOT CMAKE_CROSSCOMPILING_EMULATOR)
  find_program(HINS_QEMU_USER NAMES ${HINS_QEMU_NAME}-static ${HINS_QEMU_NAME})
  if(HINS_QEMU_USER)
    set(CMAKE_CROSSCOMPILING_EMULATOR "${HINS_QEMU_USER}")
  endif()
endif()
