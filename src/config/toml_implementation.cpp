// toml++'s implementation, compiled once for the whole program. Everywhere else toml++ is
// included with TOML_HEADER_ONLY=0 (set by CMake), and toml++'s documentation ("Library
// Configuration", TOML_HEADER_ONLY) asks for exactly one translation unit that defines
// TOML_IMPLEMENTATION before including it: this one.
#define TOML_IMPLEMENTATION
#include <toml++/toml.h>
