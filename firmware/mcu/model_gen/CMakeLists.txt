# Host program that writes a compiled model as a C++ source for firmware/mcu:
# the model becomes a constant (flash) and the file carries the outputs the host
# core computes for a set of inputs, so the MCU build can be checked against them.
cmake_minimum_required(VERSION 3.25)
project(glovebridge_mcu_model_gen LANGUAGES CXX C)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
add_compile_options(-Wall -Wextra -Werror)
set(top ${CMAKE_CURRENT_SOURCE_DIR}/../../..)
add_subdirectory(${top}/firmware/core ${CMAKE_CURRENT_BINARY_DIR}/core)
add_subdirectory(${top}/firmware/files ${CMAKE_CURRENT_BINARY_DIR}/files)
add_subdirectory(${top}/firmware/model ${CMAKE_CURRENT_BINARY_DIR}/model)
add_executable(mcu_model_gen model_gen.cpp)
target_link_libraries(mcu_model_gen PRIVATE glovebridge_model glovebridge_core)
target_include_directories(mcu_model_gen PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)  # mcu_capacity.hpp
