add_executable(host_tools_tests
  test_least_squares.cpp
  test_resample.cpp
  test_fit.cpp
  test_fit_readback.cpp
  test_evaluate.cpp
  test_calibration.cpp
  test_glovectl_cli.cpp
  test_real_data.cpp
  test_sensor_recording.cpp
  test_user_range.cpp)
target_link_libraries(host_tools_tests PRIVATE glovebridge_fitting glovebridge_evaluation
                      glovebridge_model GTest::gtest_main)
target_compile_definitions(host_tools_tests PRIVATE GLOVECTL_PATH="$<TARGET_FILE:glovectl>"
  GLOVEBRIDGE_DATA_DIR="${GLOVEBRIDGE_SHARED_DIR}/data/west-hogan-r2g")
add_dependencies(host_tools_tests glovectl)
gtest_discover_tests(host_tools_tests DISCOVERY_TIMEOUT 60)
