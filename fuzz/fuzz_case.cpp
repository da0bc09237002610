// libFuzzer target: a case file's text through the TOML reader, validation and the model build
// (config::read_case_text → model::System), as `raceway run` reads it before any work.
#include <cstddef>
#include <cstdint>

#include "fuzz_support.hpp"
#include "raceway/config/case_config.hpp"
#include "raceway/model/system.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  raceway::fuzz::expect_contract([&] {
    const raceway::config::Case c =
        raceway::config::read_case_text(raceway::fuzz::text_of(data, size), RACEWAY_FUZZ_CASE_PATH);
    raceway::model::SystemData scratch = raceway::model::make_data(c.system);
    (void)scratch;
  });
  return 0;
}
