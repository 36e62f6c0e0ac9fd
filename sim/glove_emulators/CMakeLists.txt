# Simulator stand-ins for the glove inputs: they speak the same bytes as the
# hardware, so the real parsers in hal/inputs run against them.
add_library(glovebridge_sim_glove_emulators STATIC
  src/serial_glove_pty.cpp
  src/usb_reports.cpp
  src/iio_tree.cpp)
target_include_directories(glovebridge_sim_glove_emulators PUBLIC include)
target_link_libraries(glovebridge_sim_glove_emulators PUBLIC glovebridge_hal_inputs glovebridge_hal_common)
find_package(Threads REQUIRED)
target_link_libraries(glovebridge_sim_glove_emulators PUBLIC Threads::Threads)

find_package(CLI11 REQUIRED)
# A serial glove on a PTY for sim boards and manual tries.
add_executable(glovebridge-sim-serial-glove tools/sim_serial_glove.cpp)
target_link_libraries(glovebridge-sim-serial-glove PRIVATE glovebridge_sim_glove_emulators CLI11::CLI11)
# Writes a USB report recording (for 5dt-usb-replay boards and tests).
add_executable(glovebridge-sim-usb-reports tools/sim_usb_reports.cpp)
target_link_libraries(glovebridge-sim-usb-reports PRIVATE glovebridge_sim_glove_emulators CLI11::CLI11)
# A moving IIO ADC folder for iio-adc boards.
add_executable(glovebridge-sim-iio tools/sim_iio.cpp)
target_link_libraries(glovebridge-sim-iio PRIVATE glovebridge_sim_glove_emulators CLI11::CLI11)
