cmake_minimum_required(VERSION 3.25)
project(glovebridge VERSION 0.1.0 LANGUAGES CXX C)

# The core (firmware/core) is pure C++20 and builds on its own; everything else
# is Linux/host code built around it.
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(GLOVEBRIDGE_CORE_ONLY "Build only the pure estimator core (microcontroller builds)" OFF)
option(GLOVEBRIDGE_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(GLOVEBRIDGE_WERROR "Treat warnings as errors" ON)
option(GLOVEBRIDGE_BENCHMARKS "Build the Google Benchmark programs" ON)

add_compile_options(-Wall -Wextra)
# GCC 12 reports -Wrestrict false positives inside libstdc++'s std::string at -O2/-O3
# (GCC bugs 105329 and 105651, fixed in GCC 13); they are not in our code.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  add_compile_options(-Wno-restrict)
endif()
if(GLOVEBRIDGE_WERROR)
  add_compile_options(-Werror)
endif()
if(GLOVEBRIDGE_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined -fno-sanitize-recover=all)
endif()

# Where the real recordings live (never copied into the repository).
set(GLOVEBRIDGE_SHARED_DIR "${CMAKE_SOURCE_DIR}/../shared" CACHE PATH "The shared/ folder beside the checkout")

add_subdirectory(firmware)
if(NOT GLOVEBRIDGE_CORE_ONLY)
  add_subdirectory(hal)
  add_subdirectory(sim)
  # The calibration workflow and the probe program sit on the glove inputs.
  if(TARGET glovebridge_hal_inputs)
    add_subdirectory(firmware/calibration)
    add_subdirectory(firmware/probe)
  endif()
  # The bridge program comes after the HAL parts so it can see which exist.
  add_subdirectory(firmware/bridge)
  add_subdirectory(host_tools)
  include(CTest)
  if(BUILD_TESTING)
    add_subdirectory(tests)
  endif()
  if(GLOVEBRIDGE_BENCHMARKS AND EXISTS ${CMAKE_SOURCE_DIR}/benchmarks/CMakeLists.txt)
    add_subdirectory(benchmarks)
  endif()
  if(EXISTS ${CMAKE_SOURCE_DIR}/packaging/CMakeLists.txt)
    add_subdirectory(packaging)
  endif()
endif()
