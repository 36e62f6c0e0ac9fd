add_executable(host_tools_tests
  test_bvh.cpp
  ${PROJECT_SOURCE_DIR}/host_tools/glovectl/recording_writer.cpp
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
                      glovebridge_model glovebridge_hal_common GTest::gtest_main)
target_include_directories(host_tools_tests PRIVATE ${PROJECT_SOURCE_DIR}/host_tools/glovectl)
target_compile_definitions(host_tools_tests PRIVATE GLOVECTL_PATH="$<TARGET_FILE:glovectl>"
  GLOVEBRIDGE_DATA_DIR="${GLOVEBRIDGE_SHARED_DIR}/data/west-hogan-r2g"
  GLOVEBRIDGE_SHARED_DATA="${GLOVEBRIDGE_SHARED_DIR}/data")
add_dependencies(host_tools_tests glovectl)
gtest_discover_tests(host_tools_tests DISCOVERY_TIMEOUT 60)

# glovectl fit with its defaults writes the shipped model byte for byte.
add_test(NAME host_tools.fit_writes_shipped_model
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/fit_writes_shipped_model.sh $<TARGET_FILE:glovectl>
                 ${CMAKE_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/fitted_default.gbm)
set_tests_properties(host_tools.fit_writes_shipped_model PROPERTIES TIMEOUT 360 SKIP_RETURN_CODE 77)
