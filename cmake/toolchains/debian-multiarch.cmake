# Shared part of the Linux cross toolchains: Debian 12's cross compilers
# (g++-<triplet>) with the target's libraries installed as multiarch packages
# (`dpkg --add-architecture arm64`, then `apt-get install libusb-1.0-0-dev:arm64`).
# The including file sets GLOVEBRIDGE_TRIPLET, CMAKE_SYSTEM_PROCESSOR,
# GLOVEBRIDGE_QEMU and GLOVEBRIDGE_DEB_ARCH before including this one.
set(CMAKE_SYSTEM_NAME Linux)

set(CMAKE_C_COMPILER ${GLOVEBRIDGE_TRIPLET}-gcc)
set(CMAKE_CXX_COMPILER ${GLOVEBRIDGE_TRIPLET}-g++)

# Multiarch: the target's libraries and CMake package files live in
# /usr/lib/<triplet>, its headers in /usr/include (and /usr/include/<triplet>),
# beside the build machine's own. Naming the library architecture makes every
# find_* look in the target's directory instead of the build machine's; the
# root stays / because that is where multiarch puts them.
set(CMAKE_LIBRARY_ARCHITECTURE ${GLOVEBRIDGE_TRIPLET})
set(CMAKE_FIND_ROOT_PATH /)

# pkg-config must read the target's .pc files only: an amd64 libusb found here
# would link (or fail to) far from where the mistake was made.
set(ENV{PKG_CONFIG_LIBDIR} "/usr/lib/${GLOVEBRIDGE_TRIPLET}/pkgconfig:/usr/share/pkgconfig")
set(ENV{PKG_CONFIG_PATH} "")
set(ENV{PKG_CONFIG_SYSROOT_DIR} "")

# Target programs (tests, GoogleTest discovery) run under qemu user-mode
# emulation. -L points the emulator's dynamic loader at the cross libc and
# libstdc++ in /usr/<triplet>; anything missing there (libusb, libgpiod...)
# falls back to the multiarch copy under /usr/lib/<triplet>.
find_program(GLOVEBRIDGE_QEMU_PROGRAM NAMES ${GLOVEBRIDGE_QEMU}-static ${GLOVEBRIDGE_QEMU}
             DOC "qemu user-mode emulator for the target")
if(GLOVEBRIDGE_QEMU_PROGRAM)
  set(CMAKE_CROSSCOMPILING_EMULATOR ${GLOVEBRIDGE_QEMU_PROGRAM} -L /usr/${GLOVEBRIDGE_TRIPLET})
endif()

# The Debian architecture name, for the .deb (packaging/CMakeLists.txt).
set(GLOVEBRIDGE_DEB_ARCH ${GLOVEBRIDGE_DEB_ARCH} CACHE STRING "Debian architecture of the target")
