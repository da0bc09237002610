// Shared by the libFuzzer targets (docs/fuzzing.md): what counts as a correct answer to hostile
// input. An InputError (exit 2) or a ComputeError (exit 3) is; any other exception, a crash, a
// sanitizer report, a leak or a hang is a finding.
#pragma once

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <fstream>
#include <string>

#include "raceway/core/error.hpp"

namespace raceway::fuzz {

inline std::string text_of(const std::uint8_t* data, std::size_t size) {
  return std::string(reinterpret_cast<const char*>(data), size);
}

/// Run `f`, accepting the two errors of the exit-code contract (docs/exit_codes.md).
template <class F>
void expect_contract(F&& f) {
  try {
    f();
  } catch (const InputError&) {
  } catch (const ComputeError&) {
  }
}

/// A per-process scratch file in /dev/shm (RAM) with the given extension, holding `bytes`.
inline std::string scratch_file(const std::string& bytes, const char* extension) {
  static const std::string path = "/dev/shm/raceway_fuzz_" + std::to_string(::getpid()) + extension;
  std::ofstream(path, std::ios::binary | std::ios::trunc) << bytes;
  return path;
}

}  // namespace raceway::fuzz
