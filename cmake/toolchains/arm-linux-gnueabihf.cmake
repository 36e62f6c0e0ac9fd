# 32-bit ARM Linux, hard float: BeagleBone Black (Cortex-A8), 32-bit Raspberry
# Pi OS on a Pi 2 or later (Debian's armhf: ARMv7-A, Thumb-2, VFPv3-D16).
# The original Pi Zero / Pi 1 (ARMv6) cannot run Debian armhf binaries.
#   apt-get install g++-arm-linux-gnueabihf qemu-user-static
#   dpkg --add-architecture armhf && apt-get update
#   apt-get install libusb-1.0-0-dev:armhf libgpiod-dev:armhf ... (scripts/ci.d/20-cross.sh)
set(CMAKE_SYSTEM_PROCESSOR armv7l)
set(GLOVEBRIDGE_TRIPLET arm-linux-gnueabihf)
set(GLOVEBRIDGE_QEMU qemu-arm)
set(GLOVEBRIDGE_DEB_ARCH armhf)
include(${CMAKE_CURRENT_LIST_DIR}/debian-multiarch.cmake)
# GCC notes on 32-bit ARM that the passing of some structures changed in GCC 7.1
# (-Wpsabi). Everything here is built by one compiler, so it is noise.
set(CMAKE_CXX_FLAGS_INIT "-Wno-psabi")
