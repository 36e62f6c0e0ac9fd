# hal/outputs: every pose sink, found here by its name: USB-HID gadget,
# SocketCAN, OpenGloves and their simulator stand-ins (which keep the real
# encoders), the JSON lines, the live view in a terminal and the web view.
find_package(PkgConfig REQUIRED)
pkg_check_modules(LIBUSBGX REQUIRED IMPORTED_TARGET libusbgx)

add_library(glovebridge_hal_outputs STATIC
  src/hid_report.cpp
  src/fd_writer.cpp
  src/report_port.cpp
  src/hid_sink.cpp
  src/usb_gadget.cpp
  src/gadget_board.cpp
  src/can_codec.cpp
  src/candump.cpp
  src/can_port.cpp
  src/can_sink.cpp
  src/opengloves_codec.cpp
  src/opengloves_port.cpp
  src/opengloves_sink.cpp
  src/output_factory.cpp
  src/json_sink.cpp
  src/live_view.cpp
  src/live_view_layout.cpp
  src/terminal.cpp
  src/web_codec.cpp)
target_include_directories(glovebridge_hal_outputs PUBLIC include)
target_link_libraries(glovebridge_hal_outputs PUBLIC glovebridge_hal_common PRIVATE PkgConfig::LIBUSBGX)

# The live view's terminal (terminal.cpp): its cursor and clearing sequences
# from terminfo, through ncurses' libtinfo (libncurses-dev; libtinfo6 at run time).
pkg_check_modules(TINFO REQUIRED IMPORTED_TARGET tinfo)
target_link_libraries(glovebridge_hal_outputs PUBLIC PkgConfig::TINFO)

# The web view (sink web, --view web): GNU libmicrohttpd from Debian
# (libmicrohttpd-dev), when present. Cross builds without it have no web view.
pkg_check_modules(MICROHTTPD QUIET IMPORTED_TARGET libmicrohttpd)
if(MICROHTTPD_FOUND)
  target_sources(glovebridge_hal_outputs PRIVATE src/web_access.cpp src/web_listen.cpp
                 src/web_recordings.cpp src/web_server.cpp src/web_sink.cpp src/web_part.cpp)
  target_link_libraries(glovebridge_hal_outputs PUBLIC PkgConfig::MICROHTTPD)
  set(GLOVEBRIDGE_HAVE_WEB ON CACHE INTERNAL "the build has the web view")
  # Where the page's assets are found (web_server.cpp, find_web_assets).
  target_compile_definitions(glovebridge_hal_outputs PRIVATE
    GLOVEBRIDGE_WEB_SOURCE_DIR="${PROJECT_SOURCE_DIR}/web")
  # The page and three.js (npm ci: scripts/setup-web.sh) beside the program, in
  # PREFIX/share/glovebridge/web; three.js is left out, with the view then
  # refusing with its reason, when npm has not installed it.
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/web/page DESTINATION share/glovebridge/web)
  install(FILES ${PROJECT_SOURCE_DIR}/web/node_modules/three/build/three.module.js
                ${PROJECT_SOURCE_DIR}/web/node_modules/three/build/three.core.js
          DESTINATION share/glovebridge/web/three OPTIONAL)
  # The add-ons the hand needs (GLTFLoader and what it imports, OrbitControls),
  # in the folders web_server.cpp serves them from (three/addons/...).
  set(three_jsm ${PROJECT_SOURCE_DIR}/web/node_modules/three/examples/jsm)
  install(FILES ${three_jsm}/loaders/GLTFLoader.js DESTINATION share/glovebridge/web/three/addons/loaders OPTIONAL)
  install(FILES ${three_jsm}/controls/OrbitControls.js DESTINATION share/glovebridge/web/three/addons/controls OPTIONAL)
  install(FILES ${three_jsm}/utils/BufferGeometryUtils.js ${three_jsm}/utils/SkeletonUtils.js
          DESTINATION share/glovebridge/web/three/addons/utils OPTIONAL)
  install(FILES ${PROJECT_SOURCE_DIR}/web/node_modules/three/LICENSE
          DESTINATION share/doc/glovebridge RENAME three.js-LICENSE OPTIONAL)
else()
  # `sink web` is still a known type, refused with what the build lacks.
  target_sources(glovebridge_hal_outputs PRIVATE src/web_part_absent.cpp)
  set(GLOVEBRIDGE_HAVE_WEB OFF CACHE INTERNAL "the build has the web view")
endif()

# The DBC describing the CAN frames, for tests and installers.
set(GLOVEBRIDGE_DBC ${CMAKE_CURRENT_SOURCE_DIR}/can/glovebridge.dbc CACHE INTERNAL "")

# Small programs to drive the sinks from a shell script (docs/HID.md, docs/CAN.md).
add_executable(glovebridge-gadget tools/gadget_main.cpp)
target_link_libraries(glovebridge-gadget PRIVATE glovebridge_hal_outputs)
add_executable(glovebridge-emit tools/emit_main.cpp)
target_link_libraries(glovebridge-emit PRIVATE glovebridge_hal_outputs)
