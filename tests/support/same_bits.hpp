// Bit-for-bit comparison of doubles (NaN patterns included), for tests of reproducibility.
#pragma once

#include <cstring>
#include <vector>

namespace raceway::test {

inline bool same_bits(double a, double b) {
  return std::memcmp(&a, &b, sizeof a) == 0;
}

inline bool same_bits(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}

}  // namespace raceway::test
