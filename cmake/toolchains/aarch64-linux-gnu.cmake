# 64-bit ARM Linux: Raspberry Pi 4 / Zero 2 W on a 64-bit OS (Debian's arm64).
#   apt-get install g++-aarch64-linux-gnu qemu-user-static
#   dpkg --add-architecture arm64 && apt-get update
#   apt-get install libusb-1.0-0-dev:arm64 libgpiod-dev:arm64 ... (scripts/ci.d/20-cross.sh)
set(CMAKE_SYSTEM_PROCESSOR aarch64)
set(GLOVEBRIDGE_TRIPLET aarch64-linux-gnu)
set(GLOVEBRIDGE_QEMU qemu-aarch64)
set(GLOVEBRIDGE_DEB_ARCH arm64)
include(${CMAKE_CURRENT_LIST_DIR}/debian-multiarch.cmake)
