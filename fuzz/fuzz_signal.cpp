// libFuzzer target: a measured or simulated record through the io layer's public entry points
// (io::list_signals, io::read_signal), as `raceway analyze` reads it. Built once per format:
// RACEWAY_FUZZ_EXTENSION is the file name's extension (".csv", ".mat", ".h5"), the seed corpus
// holds files of that format.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "fuzz_support.hpp"
#include "raceway/io/signal_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path =
      raceway::fuzz::scratch_file(raceway::fuzz::text_of(data, size), RACEWAY_FUZZ_EXTENSION);
  std::vector<std::string> names;
  raceway::fuzz::expect_contract([&] { names = raceway::io::list_signals(path); });
  if (names.empty()) names.push_back("x");
  raceway::fuzz::expect_contract([&] { (void)raceway::io::read_signal(path, names.front()); });
  raceway::fuzz::expect_contract([&] { (void)raceway::io::read_signal(path, names.back(), 1e3); });
  return 0;
}
