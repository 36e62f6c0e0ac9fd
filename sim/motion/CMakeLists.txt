# The simulated glove: synthetic or recorded hand motion through the sensor model.
add_library(glovebridge_sim_motion STATIC
  src/recording_player.cpp
  src/sim_glove.cpp
  src/synthetic_cycle.cpp
  src/model_cycle.cpp)
target_include_directories(glovebridge_sim_motion PUBLIC include)
target_link_libraries(glovebridge_sim_motion PUBLIC glovebridge_recording glovebridge_hal_common)
