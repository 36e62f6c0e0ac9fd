# Bare-metal Cortex-M4F (STM32F4, nRF52 class): Debian's gcc-arm-none-eabi with
# newlib (libnewlib-arm-none-eabi, libstdc++-arm-none-eabi-newlib). Only the
# estimator core builds here: see firmware/mcu/ and docs/PERFORMANCE.md.
set(CMAKE_SYSTEM_NAME Generic)
set(CMAKE_SYSTEM_PROCESSOR cortex-m4)

set(CMAKE_C_COMPILER arm-none-eabi-gcc)
set(CMAKE_CXX_COMPILER arm-none-eabi-g++)
set(CMAKE_SIZE arm-none-eabi-size CACHE FILEPATH "size of the target's objects")
# There is no OS to link a test program against while CMake probes the compiler.
set(CMAKE_TRY_COMPILE_TARGET_TYPE STATIC_LIBRARY)

set(GLOVEBRIDGE_MCU_FLAGS "-mcpu=cortex-m4 -mthumb -mfpu=fpv4-sp-d16 -mfloat-abi=hard")
# -ffunction-sections/-fdata-sections with --gc-sections keep only what the
# step reaches; no exceptions, RTTI or thread-safe statics on a single core.
set(CMAKE_C_FLAGS_INIT "${GLOVEBRIDGE_MCU_FLAGS} -ffunction-sections -fdata-sections")
set(CMAKE_CXX_FLAGS_INIT
    "${GLOVEBRIDGE_MCU_FLAGS} -ffunction-sections -fdata-sections -fno-exceptions -fno-rtti -fno-threadsafe-statics")
set(CMAKE_EXE_LINKER_FLAGS_INIT "${GLOVEBRIDGE_MCU_FLAGS} -Wl,--gc-sections --specs=nano.specs --specs=nosys.specs")
# MinSizeRel is -Os.
set(CMAKE_CXX_FLAGS_MINSIZEREL_INIT "-Os -DNDEBUG")

set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE ONLY)
