# The OS-free core (hal/, firmware/, drivers/) and the bare-metal images of platform/cortex-m7
# on an Arm Cortex-M7 with double-precision FPU (fpv5-d16: the STM32H7's, and qemu's
# mps2-an500), newlib's C and maths library, no heap (docs/cortex-m7.md).
set(CMAKE_SYSTEM_NAME Generic)
set(CMAKE_SYSTEM_PROCESSOR arm)
set(CMAKE_C_COMPILER arm-none-eabi-gcc)
set(CMAKE_CXX_COMPILER arm-none-eabi-g++)
set(CMAKE_ASM_COMPILER arm-none-eabi-gcc)
# Compiler checks cannot link without the platform's startup code and linker script.
set(CMAKE_TRY_COMPILE_TARGET_TYPE STATIC_LIBRARY)
# -fno-threadsafe-statics: no __cxa_guard_* (one thread, no locks); -fcallgraph-info=su writes
# each object's call graph with stack usage (.ci), which tests/target/check_budgets.py walks.
# EIGEN_GEMM_TO_COEFFBASED_THRESHOLD: fixed-size products up to 19x19x19 (rows + cols + depth
# < 64) take Eigen's coefficient-based path, never its blocked GEMM with its workspace.
set(_m7_flags "-mcpu=cortex-m7 -mthumb -mfpu=fpv5-d16 -mfloat-abi=hard -ffunction-sections -fdata-sections -fno-exceptions -fno-rtti -fno-threadsafe-statics -fno-use-cxa-atexit -fcallgraph-info=su -Wno-psabi -DEIGEN_GEMM_TO_COEFFBASED_THRESHOLD=64")
set(CMAKE_CXX_FLAGS_INIT "${_m7_flags}")
set(CMAKE_C_FLAGS_INIT "-mcpu=cortex-m7 -mthumb -mfpu=fpv5-d16 -mfloat-abi=hard -ffunction-sections -fdata-sections -fcallgraph-info=su")
set(CMAKE_ASM_FLAGS_INIT "-mcpu=cortex-m7 -mthumb -mfpu=fpv5-d16 -mfloat-abi=hard")
# Images: no crt0 (platform/cortex-m7 has its own startup), newlib-nano, unused sections dropped.
# No -lnosys: there is no _sbrk, so anything that needs malloc fails to link.
set(CMAKE_EXE_LINKER_FLAGS_INIT "-nostartfiles --specs=nano.specs -Wl,--gc-sections -Wl,--print-memory-usage")
set(HINS_BARE_METAL ON CACHE BOOL "Bare-metal target: no OS, no heap" FORCE)
# Eigen is header-only and architecture-independent: take it from the host's Debian package.
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE BOTH)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE BOTH)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
