// The size of a PNG file from its header, for tests of the plotting scripts.
#pragma once

#include <cstdint>
#include <string>

#include "shell_command.hpp"

namespace raceway::test {

struct PngInfo {
  bool valid = false;
  std::uint32_t width = 0, height = 0;
};

/// PNG signature, then the first chunk must be IHDR (length 13) holding width and height as
/// big-endian 32-bit integers (PNG spec §11.2.2).
inline PngInfo read_png_header(const std::string& path) {
  const std::string bytes = read_text_file(path);
  PngInfo info;
  static const unsigned char signature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  if (bytes.size() < 33) return info;
  for (int i = 0; i < 8; ++i) {
    if (static_cast<unsigned char>(bytes[i]) != signature[i]) return info;
  }
  const auto be32 = [&](std::size_t at) {
    std::uint32_t v = 0;
    for (std::size_t i = 0; i < 4; ++i) v = (v << 8) | static_cast<unsigned char>(bytes[at + i]);
    return v;
  };
  if (be32(8) != 13 || bytes.compare(12, 4, "IHDR") != 0) return info;
  info.width = be32(16);
  info.height = be32(20);
  info.valid = true;
  return info;
}

}  // namespace raceway::test
