# The estimator core alone with microcontroller capacities (mcu_capacity.hpp:
# 4 motions x 32 points) and a model in flash. A project of its own, so that it configures with
# a bare-metal toolchain where nothing else of the tree could:
#   cmake -S firmware/mcu -B build/mcu-cortex-m4 \
#         --toolchain cmake/toolchains/arm-none-eabi-cortex-m4f.cmake \
#         -DCMAKE_BUILD_TYPE=MinSizeRel -DGLOVEBRIDGE_MCU_MODEL=<generated.cpp>
# (or -DCMAKE_BUILD_TYPE=Release -DGLOVEBRIDGE_MCU_PROFILE=speed: below)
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
# The image's profile. size (the default, built as MinSizeRel: -Os): the core in
# 16 KiB of flash with 2 KiB of it free, the distance search without its coarse
# pass (the pass's Q4 copy of the points would take 2.5 KiB with five motions).
# speed (built as Release: the core at -O3): the coarse pass with its Q4 points
# in flash, for a chip with 64 KiB (an STM32F4 has 256 KiB or more); the paper
# step within issue 17's 8,000 instructions. The hosted checks (mcu_check) take
# the same setting, so they run the image's search. docs/PERFORMANCE.md.
set(GLOVEBRIDGE_MCU_PROFILE size CACHE STRING "The image's profile: size (16 KiB) or speed (64 KiB)")
set_property(CACHE GLOVEBRIDGE_MCU_PROFILE PROPERTY STRINGS size speed)
if(GLOVEBRIDGE_MCU_PROFILE STREQUAL "speed")
  if(NOT CMAKE_BUILD_TYPE STREQUAL "Release")
    message(FATAL_ERROR "GLOVEBRIDGE_MCU_PROFILE speed builds with CMAKE_BUILD_TYPE=Release")
  endif()
  add_compile_definitions(GLOVEBRIDGE_COARSE_SEARCH=1)
  set(mcu_flash_kib 64)
elseif(GLOVEBRIDGE_MCU_PROFILE STREQUAL "size")
  add_compile_definitions(GLOVEBRIDGE_COARSE_SEARCH=0)
  set(mcu_flash_kib 16)
else()
  message(FATAL_ERROR "GLOVEBRIDGE_MCU_PROFILE: size or speed, not '${GLOVEBRIDGE_MCU_PROFILE}'")
endif()
# The budget size_report.sh checks: the flash region's size.
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/mcu_budget.txt "flash_kib=${mcu_flash_kib}\n")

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
  set(ld_script ${CMAKE_CURRENT_BINARY_DIR}/mps2_an386.ld)
  configure_file(${CMAKE_CURRENT_SOURCE_DIR}/mps2/mps2_an386.ld.in ${ld_script} @ONLY)
  target_link_options(core_link_test.elf PRIVATE -nostartfiles -T${ld_script}
                      -Wl,-Map=core_link_test.map)
  set_target_properties(core_link_test.elf PROPERTIES LINK_DEPENDS ${ld_script})
else()
  add_executable(mcu_check main_hosted.cpp)
  target_link_libraries(mcu_check PRIVATE mcu_model)
endif()
