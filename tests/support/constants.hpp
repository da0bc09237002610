// π for the tests. A test source takes it from here with a using-declaration in its own
// namespace (`using test::constants::kPi;`) instead of defining its own file-local constant:
// sources of the same namespace then share a unity-build translation unit without redefining it.
#pragma once

#include <numbers>

namespace raceway::test::constants {

inline constexpr double kPi = std::numbers::pi;
inline constexpr double kTwoPi = 2.0 * std::numbers::pi;

}  // namespace raceway::test::constants
