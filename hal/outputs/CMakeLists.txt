# hal/outputs: pose sinks (USB-HID gadget, SocketCAN, OpenGloves) and their
# simulator stand-ins, which keep the real encoders.
find_package(PkgConfig REQUIRED)
pkg_check_modules(LIBUSBGX REQUIRED IMPORTED_TARGET libusbgx)

add_library(glovebridge_hal_outputs STATIC
  src/hid_report.cpp
  src/fd_writer.cpp
  src/report_port.cpp
  src/hid_sink.cpp
  src/usb_gadget.cpp
  src/can_codec.cpp
  src/candump.cpp
  src/can_port.cpp
  src/can_sink.cpp
  src/opengloves_codec.cpp
  src/opengloves_sink.cpp
  src/output_factory.cpp)
target_include_directories(glovebridge_hal_outputs PUBLIC include)
target_link_libraries(glovebridge_hal_outputs PUBLIC glovebridge_hal_common PRIVATE PkgConfig::LIBUSBGX)

# The DBC describing the CAN frames, for tests and installers.
set(GLOVEBRIDGE_DBC ${CMAKE_CURRENT_SOURCE_DIR}/can/glovebridge.dbc CACHE INTERNAL "")

# Small programs to drive the sinks from a shell script (docs/HID.md, docs/CAN.md).
add_executable(glovebridge-gadget tools/gadget_main.cpp)
target_link_libraries(glovebridge-gadget PRIVATE glovebridge_hal_outputs)
add_executable(glovebridge-emit tools/emit_main.cpp)
target_link_libraries(glovebridge-emit PRIVATE glovebridge_hal_outputs)
