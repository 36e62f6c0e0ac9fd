add_library(glovebridge_hal_common STATIC src/board.cpp src/clock.cpp)
target_include_directories(glovebridge_hal_common PUBLIC include)
