# Glove inputs on Linux: 5DT over USB (hidraw, libusb) and serial, flex sensors
# over IIO, the button and LED over libgpiod, the eq. 4 calibration flow.
find_package(PkgConfig REQUIRED)
pkg_check_modules(LIBUSB REQUIRED IMPORTED_TARGET libusb-1.0)
pkg_check_modules(LIBGPIOD REQUIRED IMPORTED_TARGET libgpiod)
find_package(nlohmann_json REQUIRED)

add_library(glovebridge_hal_inputs STATIC
  src/fivedt_usb.cpp
  src/hidraw_lookup.cpp
  src/hidraw_link.cpp
  src/libusb_link.cpp
  src/usb_glove_source.cpp
  src/usb_report_file.cpp
  src/usb_replay_source.cpp
  src/serial_layout.cpp
  src/serial_framer.cpp
  src/serial_port.cpp
  src/serial_glove_source.cpp
  src/flex_range.cpp
  src/iio_adc_source.cpp
  src/button_led.cpp
  src/gpio_line.cpp
  src/calibration_fit.cpp
  src/calibration_flow.cpp
  src/capture.cpp
  src/source_factory.cpp)
target_include_directories(glovebridge_hal_inputs PUBLIC include
  # model_spec.hpp only (header structs), for calibration_model.hpp
  ${CMAKE_CURRENT_SOURCE_DIR}/../../firmware/model/include)
target_link_libraries(glovebridge_hal_inputs
  PUBLIC glovebridge_hal_common
  PRIVATE glovebridge_files glovebridge_model PkgConfig::LIBUSB PkgConfig::LIBGPIOD nlohmann_json::nlohmann_json)

# A small shell-friendly program for the qemu tests (and for people at a board):
# capture frames from a board's source, wait on the button, drive the LED,
# run the calibration. See docs/INPUTS.md.
find_package(CLI11 REQUIRED)
add_executable(glovebridge-probe tools/probe_main.cpp)
target_link_libraries(glovebridge-probe PRIVATE glovebridge_hal_inputs CLI11::CLI11)
install(TARGETS glovebridge-probe RUNTIME DESTINATION bin)
