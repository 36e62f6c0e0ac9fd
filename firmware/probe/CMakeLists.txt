# A small shell-friendly program for the qemu tests (and for people at a board):
# capture frames from a board's source, wait on the button, drive the LED,
# run the calibration. See docs/INPUTS.md. A program, so it sits above the HAL
# and the calibration workflow it runs.
find_package(CLI11 REQUIRED)
find_package(nlohmann_json REQUIRED)
add_executable(glovebridge-probe probe_main.cpp)
target_link_libraries(glovebridge-probe PRIVATE glovebridge_calibration glovebridge_hal_inputs
                      CLI11::CLI11 nlohmann_json::nlohmann_json)
install(TARGETS glovebridge-probe RUNTIME DESTINATION bin)
