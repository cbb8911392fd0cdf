# Cross-building the robot's process for a Raspberry Pi's aarch64 (issue 26; `make robot-arm64`):
# Debian's crossbuild-essential-arm64 compilers, the arm64 libraries installed beside the host's
# through multiarch (/usr/lib/aarch64-linux-gnu), and the tests run under qemu-aarch64-static,
# called directly (binfmt handlers may not be registered). The arm64 loader and C library are the
# multiarch libc6:arm64's, so qemu needs no sysroot.
set(CMAKE_SYSTEM_NAME Linux)
set(CMAKE_SYSTEM_PROCESSOR aarch64)
set(CMAKE_C_COMPILER aarch64-linux-gnu-gcc)
set(CMAKE_CXX_COMPILER aarch64-linux-gnu-g++)
set(CMAKE_LIBRARY_ARCHITECTURE aarch64-linux-gnu)
set(CMAKE_CROSSCOMPILING_EMULATOR qemu-aarch64-static)
# Libraries, headers and CMake packages of the target only; programs (python3, mosquitto) the
# host's.
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(ENV{PKG_CONFIG_LIBDIR} "/usr/lib/aarch64-linux-gnu/pkgconfig:/usr/share/pkgconfig")
