# The Debian package (cpack -G DEB): the bridge, glovectl and the board tools,
# board files and a default configuration under /etc/glovebridge/, systemd units
# (gadget setup as root, the bridge unprivileged) and udev rules. Tested by
# scripts/ci.d/30-package.sh; installing on a board is in docs/BOARDS.md.
set(pkg ${CMAKE_CURRENT_SOURCE_DIR})
# cpack (and `make install`) must not build every target first: the package
# needs only the programs below, which scripts/ci.d/30-package.sh builds.
set(CMAKE_SKIP_INSTALL_ALL_DEPENDENCY ON CACHE BOOL "install does not build all")

# The shell-friendly tools the units and docs use, defined in hal/.
foreach(tool glovebridge-gadget glovebridge-emit)
  if(TARGET ${tool})
    install(TARGETS ${tool} RUNTIME DESTINATION bin)
  endif()
endforeach()

file(GLOB board_files ${CMAKE_SOURCE_DIR}/boards/*.board)
install(FILES ${board_files} DESTINATION /etc/glovebridge/boards)
install(FILES ${pkg}/etc/glovebridge.conf DESTINATION /etc/glovebridge)
install(FILES ${pkg}/systemd/glovebridge.service ${pkg}/systemd/glovebridge-gadget.service
        DESTINATION /lib/systemd/system)
install(FILES ${pkg}/systemd/glovebridge.sysusers DESTINATION lib/sysusers.d RENAME glovebridge.conf)
install(FILES ${pkg}/udev/60-glovebridge.rules DESTINATION /lib/udev/rules.d)
install(FILES ${CMAKE_SOURCE_DIR}/README.md DESTINATION share/doc/glovebridge)
foreach(doc BOARDS.md FLASHING.md)
  if(EXISTS ${CMAKE_SOURCE_DIR}/docs/${doc})
    install(FILES ${CMAKE_SOURCE_DIR}/docs/${doc} DESTINATION share/doc/glovebridge)
  endif()
endforeach()

# Every file under /etc is a conffile: dpkg keeps a user's edits on upgrade.
set(conffiles "/etc/glovebridge/glovebridge.conf\n")
foreach(b ${board_files})
  get_filename_component(n ${b} NAME)
  string(APPEND conffiles "/etc/glovebridge/boards/${n}\n")
endforeach()
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/conffiles "${conffiles}")

set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME glovebridge)
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_CONTACT "glovebridge maintainers <glovebridge@localhost>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "data glove to 15 joint angles over USB-HID and CAN")
set(CPACK_PACKAGE_DESCRIPTION
    "glovebridge reads a 5-sensor data glove (5DT Data Glove 5 Ultra or flex sensors),\n estimates 15 finger joint angles in fixed point and emits them as a USB-HID gadget,\n on SocketCAN and other outputs. Includes glovectl (fit, evaluate, calibrate, inspect).")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION misc)
set(CPACK_DEBIAN_PACKAGE_CONTROL_EXTRA ${pkg}/debian/postinst ${pkg}/debian/postrm
    ${CMAKE_CURRENT_BINARY_DIR}/conffiles)
set(CPACK_DEBIAN_PACKAGE_CONTROL_STRICT_PERMISSION ON)
if(CMAKE_CROSSCOMPILING)
  # dpkg-shlibdeps cannot resolve the cross toolchain's own libstdc++ to the
  # target's package, so the dependencies are named (Debian 12's sonames).
  set(CPACK_DEBIAN_PACKAGE_ARCHITECTURE ${GLOVEBRIDGE_DEB_ARCH})
  set(CPACK_DEBIAN_PACKAGE_DEPENDS
      "libc6 (>= 2.36), libstdc++6 (>= 12), libgcc-s1, zlib1g, libusb-1.0-0, libgpiod2, libusbgx2, libhidapi-hidraw0, libsystemd0, libtinfo6")
  # The web view's server (hal/outputs, when libmicrohttpd-dev was there to build it).
  if(GLOVEBRIDGE_HAVE_WEB)
    string(APPEND CPACK_DEBIAN_PACKAGE_DEPENDS ", libmicrohttpd12")
  endif()
else()
  set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
endif()
include(CPack)
