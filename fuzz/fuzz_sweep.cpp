// libFuzzer target: a sweep file's text through the sweep reader (axes, the generated case list,
// every case checked as a case), with base cases resolved against examples/.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "fuzz_support.hpp"
#include "raceway/config/sweep_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  raceway::fuzz::expect_contract([&] {
    (void)raceway::config::read_sweep_text(
        raceway::fuzz::text_of(data, size), RACEWAY_FUZZ_SWEEP_PATH,
        [](const raceway::config::Case&) {
          return std::vector<raceway::config::RecordedSignal>{{"shaft.x", "m"}, {"mass.x", "m"}};
        });
  });
  return 0;
}
