// Issue 14 item 7: a 50 s run at 20 kHz with 5 float32 channels fits in < 25 MB (HDF5, no
// compression). Written through the same ResultsWriter as `raceway run`, without simulating.
#include <gtest/gtest.h>
#include <unistd.h>

#include <array>
#include <cmath>
#include <filesystem>
#include <string>

#include "raceway/io/results_file.hpp"

namespace raceway::io {
namespace {

TEST(ResultsSize, FiftySecondsOfFiveFloat32ChannelsUnder25MB) {
  const auto path = std::filesystem::temp_directory_path() /
                    ("raceway_size_" + std::to_string(::getpid()) + ".h5");
  const std::size_t rows = 50 * 20000 + 1;
  {
    ResultsWriter writer(path.string(),
                         {{"shaft.z", "m", ""},
                          {"shaft.velocity.z", "m/s", ""},
                          {"shaft.acceleration.z", "m/s^2", ""},
                          {"upper.force.z", "N", ""},
                          {"housing.acceleration.z", "m/s^2", ""}},
                         {}, ResultsFormat::hdf5, kDefaultChunkRows, {.float32 = true});
    std::array<double, 5> values{};
    for (std::size_t i = 0; i < rows; ++i) {
      const double t = static_cast<double>(i) / 20000.0;
      for (std::size_t c = 0; c < values.size(); ++c) values[c] = std::sin(777.0 * t + c);
      writer.append(t, values);
    }
    writer.finish(true, "");
  }
  const auto size = std::filesystem::file_size(path);
  std::filesystem::remove(path);
  EXPECT_LT(size, 25u * 1000u * 1000u) << size << " bytes";
}

}  // namespace
}  // namespace raceway::io
