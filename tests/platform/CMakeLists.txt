# tests/platform: the platforms' own code (platform/linux on this machine).
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/linux/CMakeLists.txt AND CMAKE_SYSTEM_NAME STREQUAL "Linux")
  add_subdirectory(linux)
endif()
