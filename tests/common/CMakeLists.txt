# tests/common: hal/common, the parts every HAL layer shares (the board file
# parser and its typed getters, the number formatter, the serial rates).
add_executable(common_tests test_board_parser.cpp test_number_text.cpp test_pose_curl.cpp test_raw_tty.cpp
                            test_serial_speed.cpp)
target_link_libraries(common_tests PRIVATE glovebridge_hal_common GTest::gtest_main)
gtest_discover_tests(common_tests DISCOVERY_TIMEOUT 60)
