cmake_minimum_required(VERSION 3.25)
project(hins VERSION 0.1.0 DESCRIPTION "Hybrid INS for fast-spinning vehicles" LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

# What gets built. The OS-free core (hal, firmware, drivers) always; host_sim (hins-sim, hins-tlm)
# and the tests on the host and for a Linux target (cross-built tests run under qemu-user, see
# toolchain/linux-cross-common.cmake), not for a bare-metal one; platform/linux for Linux.
if(CMAKE_CROSSCOMPILING AND NOT CMAKE_SYSTEM_NAME STREQUAL "Linux")
  set(_hins_with_os OFF)
else()
  set(_hins_with_os ON)
endif()
option(HINS_BUILD_HOST_SIM "Build host_sim (hins-sim, hins-tlm) and the tests" ${_hins_with_os})
option(HINS_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)

# Warnings are errors in the project's own code on the compilers it is built and tested with
# (Debian 12's GCC 12, its cross GCCs, Clang 14): CI, the presets and every developer build. A
# newer compiler's new warnings must not break a user's release build, so there they stay
# warnings unless asked for (-DHINS_WERROR=ON).
if((CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13) OR
   (CMAKE_CXX_COMPILER_ID STREQUAL "Clang" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 15))
  set(_hins_werror_default ON)
else()
  set(_hins_werror_default OFF)
endif()
option(HINS_WERROR "Treat warnings as errors (default: on for the compilers the project is tested with)"
       ${_hins_werror_default})
add_compile_options(-Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor)
if(HINS_WERROR)
  add_compile_options(-Werror)
elseif(_hins_werror_default STREQUAL "OFF")
  message(STATUS "hins: ${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER_VERSION} is newer than the tested compilers: "
                 "warnings are not errors (-DHINS_WERROR=ON to make them so)")
endif()
# GCC 12's -Wrestrict misfires inside libstdc++'s std::string operator+ at -O3 on 32-bit targets
# (armhf-linux; GCC bug 105651, fixed in 13): off there only.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13 AND CMAKE_SIZEOF_VOID_P EQUAL 4)
  add_compile_options(-Wno-restrict)
endif()
# 32-bit ARM: no notes that GCC 7.1 changed how std::span is passed (everything here is GCC 12).
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_SYSTEM_PROCESSOR MATCHES "^arm")
  add_compile_options(-Wno-psabi)
endif()

if(HINS_SANITIZE)
  # vptr checks need RTTI, which the OS-free core is built without.
  add_compile_options(-fsanitize=address,undefined -fno-sanitize=vptr -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)

# Options every OS-free core target carries (hal/, firmware/, drivers/).
add_library(hins_core_options INTERFACE)
target_compile_definitions(hins_core_options INTERFACE
  EIGEN_MPL2_ONLY
  $<$<BOOL:${HINS_BARE_METAL}>:EIGEN_NO_MALLOC>
  # Debug builds trap any Eigen heap allocation inside the sections the firmware marks as the loop.
  $<$<CONFIG:Debug>:EIGEN_RUNTIME_NO_MALLOC>)
# The core is built without exceptions and RTTI; consumers (tests, host_sim) keep their own flags.
function(hins_core_target target)
  target_compile_options(${target} PRIVATE -fno-exceptions -fno-rtti)
  target_link_libraries(${target} PUBLIC hins_core_options)
endfunction()

add_subdirectory(hal)
add_subdirectory(firmware)
add_subdirectory(drivers)
add_subdirectory(platform)

if(HINS_BUILD_HOST_SIM)
  enable_testing()
  add_subdirectory(host_sim)
  add_subdirectory(tests)
endif()

# `cpack` makes the Debian package of a Linux build (hins-fw, hins-tlm, board file, service).
if(CMAKE_SYSTEM_NAME STREQUAL "Linux" AND HINS_BUILD_HOST_SIM)
  include(platform/linux/packaging/packaging.cmake)
endif()
