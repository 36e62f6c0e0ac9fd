# The calibration workflow (firmware/calibration): the fit, its files, the flow
# as a state machine and end to end on a PTY glove with a pipe button.
add_executable(calibration_tests test_calibration.cpp)
target_include_directories(calibration_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../support)
target_link_libraries(calibration_tests PRIVATE glovebridge_calibration glovebridge_sim_glove_emulators
                      GTest::gtest_main)
gtest_discover_tests(calibration_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS calibration)
