# Scoring models against joint recordings (glovectl eval): runs the fixed-point
# core or the double reference over the simulated glove.
find_package(nlohmann_json 3 REQUIRED)
add_library(glovebridge_evaluation STATIC
  src/folds.cpp
  src/methods.cpp
  src/metrics.cpp
  src/playback.cpp
  src/report.cpp
  src/response.cpp
  src/splits.cpp
  src/tuning.cpp
  src/user_range.cpp)
target_include_directories(glovebridge_evaluation PUBLIC include)
target_link_libraries(glovebridge_evaluation PUBLIC glovebridge_fitting glovebridge_core
  glovebridge_reference glovebridge_recording nlohmann_json::nlohmann_json)
