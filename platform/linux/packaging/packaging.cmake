# platform/linux/packaging: `cpack` in a Linux build folder makes the Debian package `hins`
# for that build's target (build/aarch64-linux -> hins_<version>_arm64.deb, build/armhf-linux ->
# _armhf.deb; a host build -> _amd64.deb): hins-fw, hins-tlm, the default board file as the
# conffile /etc/hins/board.toml, the systemd service, udev rules and the maintainer scripts
# that create the service's user. Included from the root CMakeLists.txt for Linux builds with
# host_sim's libraries (hins-fw needs them). README.md, "On a board"; docs/board.md, "Linux board".
set(_pkg ${CMAKE_CURRENT_LIST_DIR})
set(_boards ${PROJECT_SOURCE_DIR}/platform/linux/boards)

# hins-fw installs itself (platform/linux/CMakeLists.txt); hins-tlm is host_sim's.
if(TARGET hins-tlm)
  install(TARGETS hins-tlm RUNTIME DESTINATION bin)
endif()
set(_control_extra ${_pkg}/debian/postinst ${_pkg}/debian/prerm ${_pkg}/debian/postrm)
if(EXISTS ${_boards}/reference.toml)
  # The reference board's file and the firmware scenario it names (relative to its folder).
  # Conffiles: an upgrade keeps the board's edited copies (dpkg asks or keeps them).
  install(FILES ${_boards}/reference.toml DESTINATION /etc/hins RENAME board.toml)
  install(FILES ${_boards}/reference-firmware.toml DESTINATION /etc/hins)
  file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/hins-deb/conffiles
       "/etc/hins/board.toml\n/etc/hins/reference-firmware.toml\n")
  list(APPEND _control_extra ${CMAKE_CURRENT_BINARY_DIR}/hins-deb/conffiles)
endif()
install(FILES ${_pkg}/hins-fw.service DESTINATION /lib/systemd/system)
install(FILES ${_pkg}/60-hins.rules DESTINATION /lib/udev/rules.d)
install(FILES ${_pkg}/README.Debian ${PROJECT_SOURCE_DIR}/docs/telemetry/hins.dbc
        DESTINATION share/doc/hins)

# Debian's name of the target architecture.
if(CMAKE_SYSTEM_PROCESSOR MATCHES "^(aarch64|arm64)$")
  set(_deb_arch arm64)
elseif(CMAKE_SYSTEM_PROCESSOR MATCHES "^arm")
  set(_deb_arch armhf)
elseif(CMAKE_SYSTEM_PROCESSOR MATCHES "^(x86_64|AMD64)$")
  set(_deb_arch amd64)
else()
  set(_deb_arch ${CMAKE_SYSTEM_PROCESSOR})
endif()

set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME hins)
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "hybrid INS flight navigation firmware for fast-spinning vehicles")
set(CPACK_PACKAGE_DESCRIPTION
  "hins-fw flies the 100 Hz strapdown INS with nine-accelerometer ABINS and GNSS fusion on a Linux\n board (spidev, libgpiod, SocketCAN, serial) as the systemd service hins-fw; hins-tlm decodes\n its CAN telemetry.")
set(CPACK_PACKAGE_CONTACT "hins maintainers <hins@localhost>")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_STRIP_FILES TRUE)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_ARCHITECTURE ${_deb_arch})
set(CPACK_DEBIAN_PACKAGE_SECTION misc)
set(CPACK_DEBIAN_PACKAGE_PRIORITY optional)
# The shared libraries' packages (libc6, libstdc++6, libgpiod2, zlib1g, libtomlplusplus3) from
# dpkg-shlibdeps; adduser for the maintainer scripts.
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_DEPENDS "adduser")
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "systemd, can-utils")
set(CPACK_DEBIAN_PACKAGE_CONTROL_EXTRA ${_control_extra})
set(CPACK_DEBIAN_PACKAGE_CONTROL_STRICT_PERMISSION TRUE)
include(CPack)
