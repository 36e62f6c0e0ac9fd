# Glove inputs: the real parsers and kernel interfaces this machine has (PTYs,
# FIFOs, sysfs-shaped folders), driven by the simulator stand-ins.
function(inputs_test name)
  add_executable(${name} ${ARGN})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../support)
  target_link_libraries(${name} PRIVATE glovebridge_sim_glove_emulators glovebridge_hal_inputs GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE GLOVEBRIDGE_BOARDS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../../boards")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS inputs)
endfunction()

inputs_test(inputs_usb_tests test_usb_report.cpp test_hidraw.cpp test_usb_replay.cpp)
inputs_test(inputs_serial_tests test_serial_framer.cpp test_serial_pty.cpp)
inputs_test(inputs_iio_tests test_iio.cpp)
inputs_test(inputs_button_led_tests test_button_led.cpp)
inputs_test(inputs_board_tests test_boards.cpp)

# The probe program as a script would drive it: exit codes and JSON lines.
add_test(NAME inputs_probe_cli
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/probe_cli.sh $<TARGET_FILE:glovebridge-probe>
          $<TARGET_FILE:glovebridge-sim-serial-glove> $<TARGET_FILE:glovebridge-sim-usb-reports>
          ${CMAKE_CURRENT_SOURCE_DIR}/../../boards)
