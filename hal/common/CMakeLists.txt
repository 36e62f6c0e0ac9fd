add_library(glovebridge_hal_common STATIC src/board.cpp src/board_actions.cpp src/clock.cpp src/number_text.cpp
                                         src/pose_gestures.cpp src/raw_tty.cpp src/serial_speed.cpp
                                         src/stop_signal.cpp)
target_include_directories(glovebridge_hal_common PUBLIC include)
# The hand vocabulary and capacities (headers only) come from the core.
target_link_libraries(glovebridge_hal_common PUBLIC glovebridge_core PRIVATE glovebridge_files)
