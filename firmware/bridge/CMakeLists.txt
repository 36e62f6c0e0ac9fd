# The bridge program: board file -> source -> estimator -> sinks.
find_package(CLI11 REQUIRED)
add_library(glovebridge_bridge STATIC
  board_io.cpp
  factories.cpp
  hand_run.cpp
  model_loader.cpp
  page_requests.cpp
  pipeline.cpp
  pose_convert.cpp
  service_notifier.cpp
  source_hub.cpp
  source_reporter.cpp
  terminal_watch.cpp)
target_include_directories(glovebridge_bridge PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(glovebridge_bridge PUBLIC glovebridge_core glovebridge_model
                      glovebridge_hal_common glovebridge_sim_motion)
# Every part the board file can name, through the one registry (factories.cpp).
target_link_libraries(glovebridge_bridge PUBLIC glovebridge_hal_inputs glovebridge_calibration
                      glovebridge_hal_outputs)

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

add_executable(glovebridge main.cpp)
target_link_libraries(glovebridge PRIVATE glovebridge_bridge CLI11::CLI11)
install(TARGETS glovebridge RUNTIME DESTINATION bin)
