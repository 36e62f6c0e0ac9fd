# Glove inputs on Linux: 5DT over USB (hidraw, libusb) and serial, flex sensors
# over IIO, the button and LED over libgpiod. Drivers only: the calibration
# workflow on top of them is firmware/calibration.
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
  src/capture.cpp
  src/source_factory.cpp)
target_include_directories(glovebridge_hal_inputs PUBLIC include)
target_link_libraries(glovebridge_hal_inputs
  PUBLIC glovebridge_hal_common
  PRIVATE PkgConfig::LIBUSB PkgConfig::LIBGPIOD nlohmann_json::nlohmann_json)
