# The eq. 4 calibration workflow: the button-and-LED state machine, the fit
# through model::fit_eq4, the calibration and readings files. It sits above the
# HAL (it drives a glove source, a button and an LED from hal/inputs) and above
# the model (the fit and the model's eq. 4 block); the HAL never includes it.
find_package(nlohmann_json REQUIRED)
add_library(glovebridge_calibration STATIC src/calibration_fit.cpp src/calibration_flow.cpp)
target_include_directories(glovebridge_calibration PUBLIC include)
target_link_libraries(glovebridge_calibration
  PUBLIC glovebridge_hal_inputs glovebridge_model
  PRIVATE glovebridge_files nlohmann_json::nlohmann_json)
