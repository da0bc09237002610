# Build speed: unity builds and ccache (issue 12). Included from the root CMakeLists.txt right
# after project(), before any target exists.
#
# Unity build (RACEWAY_UNITY_BUILD, ON by default): CMake compiles each target as a few large
# translation units of RACEWAY_UNITY_BATCH_SIZE sources each, so that heavy headers (Eigen,
# toml++, nlohmann json, CLI11, GoogleTest) are parsed, and their templates instantiated and
# optimised, once per batch instead of once per file. A source that cannot share a translation
# unit with others is marked SKIP_UNITY_BUILD_INCLUSION next to its target; everything else must
# stay unity-safe: no `using namespace` at file scope in a source, no file-local names (anonymous
# namespace, `static`) that another source of the same target in the same namespace also defines,
# no macros left defined at the end of a source. -DRACEWAY_UNITY_BUILD=OFF builds file by file
# (what a developer iterating on one source wants: a change recompiles one file, not a batch).
#
# ccache (RACEWAY_CCACHE, ON by default): used as the compiler launcher when found, unless a
# launcher is already set (-DCMAKE_CXX_COMPILER_LAUNCHER=... or the environment variable of that
# name; -DCMAKE_CXX_COMPILER_LAUNCHER= with nothing turns it off, as does CCACHE_DISABLE=1).
# Set up so that a clone in another directory hits the cache (CI builds a fresh clone each time):
#   - base_dir = the source directory: absolute paths under it are rewritten to relative ones
#     before hashing;
#   - hash_dir = false: the working directory is not hashed (it is stored in -g debug info, so a
#     hit may carry another clone's directory there: harmless);
#   - -fmacro-prefix-map=<source dir>/= : __FILE__ (GoogleTest's failure messages) is relative
#     to the source directory, so the preprocessed text is the same in every clone.
# CMake's unity sources include their members by absolute path, so a unity batch never hits in
# ccache's direct mode from another directory; it hits in the preprocessor mode (which hashes
# include paths made relative to base_dir) at the cost of one preprocessing run.
include_guard(GLOBAL)

option(RACEWAY_UNITY_BUILD "Compile each target as a few large translation units (unity build)" ON)
set(RACEWAY_UNITY_BATCH_SIZE 8 CACHE STRING "Sources per unity translation unit")
if(RACEWAY_UNITY_BUILD)
  set(CMAKE_UNITY_BUILD ON)
  set(CMAKE_UNITY_BUILD_BATCH_SIZE ${RACEWAY_UNITY_BATCH_SIZE})
else()
  set(CMAKE_UNITY_BUILD OFF)
endif()

option(RACEWAY_CCACHE "Use ccache as the compiler launcher when it is found" ON)
if(RACEWAY_CCACHE AND NOT DEFINED CMAKE_CXX_COMPILER_LAUNCHER
   AND NOT DEFINED ENV{CMAKE_CXX_COMPILER_LAUNCHER})
  find_program(RACEWAY_CCACHE_PROGRAM ccache)
  if(RACEWAY_CCACHE_PROGRAM)
    # ccache 4.7 (Debian 12) takes its settings from the environment only, hence `cmake -E env`.
    set(CMAKE_CXX_COMPILER_LAUNCHER
        ${CMAKE_COMMAND} -E env CCACHE_BASEDIR=${CMAKE_SOURCE_DIR} CCACHE_NOHASHDIR=1
        ${RACEWAY_CCACHE_PROGRAM})
    message(STATUS "Raceway: compiling through ccache (${RACEWAY_CCACHE_PROGRAM})")
  endif()
endif()

include(CheckCXXCompilerFlag)
check_cxx_compiler_flag("-fmacro-prefix-map=${CMAKE_SOURCE_DIR}/=" RACEWAY_HAVE_MACRO_PREFIX_MAP)
if(RACEWAY_HAVE_MACRO_PREFIX_MAP)
  add_compile_options("-fmacro-prefix-map=${CMAKE_SOURCE_DIR}/=")
endif()
