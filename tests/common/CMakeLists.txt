# tests/common: hal/common, the parts every HAL layer shares (the board file
# parser and its typed getters, the number formatter, the serial rates).
add_executable(common_tests test_board_parser.cpp test_number_text.cpp test_pose_curl.cpp test_raw_tty.cpp
                            test_serial_speed.cpp)
target_link_libraries(common_tests PRIVATE glovebridge_hal_common GTest::gtest_main)
gtest_discover_tests(common_tests DISCOVERY_TIMEOUT 60)

# The HAL is drivers only: no hal/ file includes or links a layer above it
# (firmware/model, firmware/calibration, ...); the self-test proves the check
# refuses one, with its FILE:LINE.
add_test(NAME hal_includes_nothing_above
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_hal_layers.sh ${CMAKE_SOURCE_DIR}/hal)
add_test(NAME hal_layers_check_refuses COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_hal_layers.sh --self-test)
