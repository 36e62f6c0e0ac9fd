# Joint recordings (the CSV format of ../shared/data/README.md) and the simulated
# 5-sensor glove built on them. Host code: used by the simulator and by glovectl.
add_library(glovebridge_recording STATIC src/joint_csv.cpp src/sensor_model.cpp)
target_include_directories(glovebridge_recording PUBLIC include)
target_link_libraries(glovebridge_recording PUBLIC glovebridge_model_spec PRIVATE glovebridge_files)
