# Fitting models from joint recordings (glovectl fit, calibrate): host code, Eigen.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(nlohmann_json 3 REQUIRED)
add_library(glovebridge_fitting STATIC
  src/bvh_flexion.cpp
  src/bvh_parse.cpp
  src/calibration.cpp
  src/dataset.cpp
  src/fit.cpp
  src/least_squares.cpp
  src/natural_fit.cpp
  src/resample.cpp
  src/sensor_recording.cpp)
target_include_directories(glovebridge_fitting PUBLIC include)
target_link_libraries(glovebridge_fitting PUBLIC glovebridge_model glovebridge_recording glovebridge_files Eigen3::Eigen
  nlohmann_json::nlohmann_json)
