// libFuzzer target: the unit parser (units::parse_quantity) for every dimension; the first byte
// picks the dimension. Its contract is std::invalid_argument for bad text, and a finite value
// otherwise.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <stdexcept>
#include <string_view>

#include "raceway/core/units.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const auto dimension = static_cast<raceway::units::Dimension>(
      data[0] % (static_cast<int>(raceway::units::Dimension::rotational_damping) + 1));
  const std::string_view text(reinterpret_cast<const char*>(data + 1), size - 1);
  try {
    const double value = raceway::units::parse_quantity(text, dimension);
    if (!std::isfinite(value)) std::abort();  // the parser promises finite quantities
  } catch (const std::invalid_argument&) {
  }
  return 0;
}
