# libsndfile for reading WAV/FLAC/AIFF/Ogg recordings (src/io/audio_signal.cpp, `raceway analyze`,
# docs/measured_data.md). Debian 12: libsndfile1-dev. Found through pkg-config (sndfile.pc).
# Included from the root CMakeLists.txt after the `raceway` target exists.
include_guard(GLOBAL)

find_package(PkgConfig REQUIRED)
if(NOT TARGET PkgConfig::SNDFILE)
  pkg_check_modules(SNDFILE REQUIRED IMPORTED_TARGET sndfile)
endif()

# Private: no public Raceway header includes sndfile.h.
target_link_libraries(raceway PRIVATE PkgConfig::SNDFILE)
