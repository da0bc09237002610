// Where the tests find the source tree and the `raceway` executable. Both are absolute paths of
// this build, defined in one small source that CMake generates (test_paths_<config>.cpp in the
// build directory, see tests/CMakeLists.txt) rather than by -D definitions on every test's
// command line: so they appear in no other translation unit, which then compiles to the same
// text in every clone of the repository (ccache hits from a fresh clone in another directory).
#pragma once

namespace raceway::test {

const char* source_dir();  ///< the source tree (the repository checkout) of this build
const char* cli_path();    ///< the `raceway` executable of this build

}  // namespace raceway::test

#define RACEWAY_SOURCE_DIR (::raceway::test::source_dir())
#define RACEWAY_CLI_PATH (::raceway::test::cli_path())
