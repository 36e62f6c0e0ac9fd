# glovectl subcommands from the glove inputs (hal/inputs): capture, and
# calibrate-live (the calibration workflow, firmware/calibration).
list(APPEND GLOVECTL_SOURCES
  ${CMAKE_CURRENT_LIST_DIR}/cmd_capture.cpp
  ${CMAKE_CURRENT_LIST_DIR}/cmd_calibrate_live.cpp)
list(APPEND GLOVECTL_LIBRARIES glovebridge_hal_inputs glovebridge_calibration)
