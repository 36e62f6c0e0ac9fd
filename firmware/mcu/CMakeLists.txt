# The estimator core alone with microcontroller capacities (mcu_capacity.hpp:
# 4 motions x 32 points) and a model in flash. A project of its own, so that it configures with
# a bare-metal toolchain where nothing else of the tree could:
#   cmake -S firmware/mcu -B build/mcu-cortex-m4 \
#         --toolchain cmake/toolchains/arm-none-eabi-cortex-m4f.cmake \
#         -DCMAKE_BUILD_TYPE=MinSizeRel -DGLOVEBRIDGE_MCU_MODEL=<generated.cpp>
# With a hosted toolchain it builds mcu_check, which runs the same cases.
cmake_minimum_required(VERSION 3.25)
project(glovebridge_mcu LANGUAGES CXX C)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
add_compile_options(-Wall -Wextra -Werror)

set(GLOVEBRIDGE_MCU_MODEL "" CACHE FILEPATH "mcu_model_gen's output (the model as C++)")
if(NOT EXISTS "${GLOVEBRIDGE_MCU_MODEL}")
  message(FATAL_ERROR "GLOVEBRIDGE_MCU_MODEL must name mcu_model_gen's output (see model_gen/)")
endif()

# The capacities reach every translation unit: the core's and ours must agree.
# They are written once, in mcu_capacity.hpp (model_gen reads the same file).
file(STRINGS ${CMAKE_CURRENT_SOURCE_DIR}/mcu_capacity.hpp mcu_capacity
     REGEX "^#define GLOVEBRIDGE_MCU_[A-Z_]+ [0-9]+$")
foreach(line IN LISTS mcu_capacity)
  string(REGEX REPLACE "^#define GLOVEBRIDGE_MCU_([A-Z_]+) ([0-9]+)$" "GLOVEBRIDGE_\\1" name "${line}")
  string(REGEX REPLACE "^#define GLOVEBRIDGE_MCU_([A-Z_]+) ([0-9]+)$" "\\2" value "${line}")
  add_compile_definitions(${name}=${value})
  set(${name} ${value})  # for firmware/core/CMakeLists.txt (GLOVEBRIDGE_PAPER_METHODS)
endforeach()
list(LENGTH mcu_capacity n)
if(NOT n EQUAL 6)
  message(FATAL_ERROR "mcu_capacity.hpp: expected 6 capacities, read ${n}")
endif()
# Per-function stack use (.su files beside the objects) for docs/PERFORMANCE.md.
add_compile_options(-fstack-usage)
set(top ${CMAKE_CURRENT_SOURCE_DIR}/../..)
add_subdirectory(${top}/firmware/core ${CMAKE_CURRENT_BINARY_DIR}/core)

add_library(mcu_model STATIC ${GLOVEBRIDGE_MCU_MODEL})
target_include_directories(mcu_model PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(mcu_model PUBLIC glovebridge_core)
target_compile_options(mcu_model PRIVATE -fno-exceptions -fno-rtti)

if(CMAKE_SYSTEM_NAME STREQUAL "Generic")
  # The check image for QEMU's mps2-an386 (a Cortex-M4): our own start-up and
  # linker script, no newlib start-up files (newlib-nano still gives memset).
  add_executable(core_link_test.elf main_baremetal.cpp mps2/startup.cpp mps2/semihosting.cpp)
  target_compile_options(core_link_test.elf PRIVATE -fno-exceptions -fno-rtti)
  target_link_libraries(core_link_test.elf PRIVATE mcu_model)
  set(ld_script ${CMAKE_CURRENT_SOURCE_DIR}/mps2/mps2_an386.ld)
  target_link_options(core_link_test.elf PRIVATE -nostartfiles -T${ld_script}
                      -Wl,-Map=core_link_test.map)
  set_target_properties(core_link_test.elf PROPERTIES LINK_DEPENDS ${ld_script})
else()
  add_executable(mcu_check main_hosted.cpp)
  target_link_libraries(mcu_check PRIVATE mcu_model)
endif()
