# The bridge program: board file -> source -> estimator -> sinks.
find_package(CLI11 REQUIRED)
add_library(glovebridge_bridge STATIC
  board_io.cpp
  factories.cpp
  hand_run.cpp
  json_sink.cpp
  live_view.cpp
  live_view_layout.cpp
  model_loader.cpp
  pipeline.cpp
  pose_convert.cpp
  service_notifier.cpp
  source_hub.cpp
  source_reporter.cpp
  terminal.cpp
  terminal_watch.cpp)
target_include_directories(glovebridge_bridge PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(glovebridge_bridge PUBLIC glovebridge_core glovebridge_model
                      glovebridge_hal_common glovebridge_sim_motion)
if(TARGET glovebridge_hal_inputs)
  target_link_libraries(glovebridge_bridge PUBLIC glovebridge_hal_inputs glovebridge_calibration)
  target_compile_definitions(glovebridge_bridge PUBLIC GLOVEBRIDGE_HAVE_INPUTS)
endif()
if(TARGET glovebridge_hal_outputs)
  target_link_libraries(glovebridge_bridge PUBLIC glovebridge_hal_outputs)
  target_compile_definitions(glovebridge_bridge PUBLIC GLOVEBRIDGE_HAVE_OUTPUTS)
endif()

# The live view's terminal (terminal.cpp): its cursor and clearing sequences
# from terminfo, through ncurses' libtinfo (libncurses-dev; libtinfo6 at run time).
find_package(PkgConfig REQUIRED)
pkg_check_modules(TINFO REQUIRED IMPORTED_TARGET tinfo)
target_link_libraries(glovebridge_bridge PUBLIC PkgConfig::TINFO)

# sd_notify (READY=1, WATCHDOG=1) for the systemd unit: libsystemd from Debian
# (libsystemd-dev). Without it the bridge cannot run under the shipped unit,
# which is Type=notify with a watchdog, so a build without it says so.
find_package(PkgConfig QUIET)
if(PkgConfig_FOUND)
  pkg_check_modules(LIBSYSTEMD QUIET IMPORTED_TARGET libsystemd)
endif()
if(LIBSYSTEMD_FOUND)
  target_link_libraries(glovebridge_bridge PUBLIC PkgConfig::LIBSYSTEMD)
  target_compile_definitions(glovebridge_bridge PUBLIC GLOVEBRIDGE_HAVE_SYSTEMD)
else()
  message(WARNING "libsystemd not found (libsystemd-dev): the bridge cannot notify systemd, "
                  "and packaging/systemd/glovebridge.service (Type=notify) will not start it")
endif()

# The web view (sink web, --view web): GNU libmicrohttpd from Debian
# (libmicrohttpd-dev), when present. Cross builds without it have no web view.
if(PkgConfig_FOUND)
  pkg_check_modules(MICROHTTPD QUIET IMPORTED_TARGET libmicrohttpd)
endif()
if(MICROHTTPD_FOUND)
  target_sources(glovebridge_bridge PRIVATE web_access.cpp web_actions.cpp web_codec.cpp
                 web_listen.cpp web_recordings.cpp web_server.cpp web_sink.cpp)
  target_link_libraries(glovebridge_bridge PUBLIC PkgConfig::MICROHTTPD)
  target_compile_definitions(glovebridge_bridge PUBLIC GLOVEBRIDGE_HAVE_WEB)
  set(GLOVEBRIDGE_HAVE_WEB ON CACHE INTERNAL "the bridge has the web view")
  # Where the page's assets are found (web_server.cpp, find_web_assets).
  target_compile_definitions(glovebridge_bridge PRIVATE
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
  set(GLOVEBRIDGE_HAVE_WEB OFF CACHE INTERNAL "the bridge has the web view")
endif()

add_executable(glovebridge main.cpp)
target_link_libraries(glovebridge PRIVATE glovebridge_bridge CLI11::CLI11)
install(TARGETS glovebridge RUNTIME DESTINATION bin)
