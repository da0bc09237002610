# libmatio for reading MATLAB .mat files (measured vibration, e.g. the CWRU bearing data) in
# src/io/signal_input.cpp (`raceway analyze`, docs/analysis.md). Debian 12: libmatio-dev.
# Found through pkg-config (matio.pc); Debian ships no CMake package files for it.
# Included from the root CMakeLists.txt after the `raceway` target exists.
include_guard(GLOBAL)

find_package(PkgConfig REQUIRED)
if(NOT TARGET PkgConfig::MATIO)
  pkg_check_modules(MATIO REQUIRED IMPORTED_TARGET matio)
endif()

# Private: no public Raceway header includes matio.h.
target_link_libraries(raceway PRIVATE PkgConfig::MATIO)

# zlib: src/io/mat_signal.cpp inflates large compressed v7 variables itself (libmatio's inflate
# is slow); libmatio already depends on it (Debian zlib1g-dev comes with libmatio-dev).
if(NOT TARGET PkgConfig::ZLIB)
  pkg_check_modules(ZLIB REQUIRED IMPORTED_TARGET zlib)
endif()
target_link_libraries(raceway PRIVATE PkgConfig::ZLIB)
