#pragma once
// Elementary functions faster than libm's where the hot loop needs them, exact to round-off.
#include <cstdint>
#include <cstring>

#include "math/hd.hpp"

namespace clod {

/// Cube root of x > 0, to full double precision: an exponent-bit first guess (within ~3 %)
/// refined by three Halley steps y <- y (y^3 + 2x) / (2 y^3 + x), each of which triples the
/// number of correct digits. About three times faster than glibc's cbrt here.
CLOD_HD double cbrt_positive(double x) {
  std::uint64_t bits;
  std::memcpy(&bits, &x, sizeof bits);
  // Divide the biased exponent (and mantissa, as a linear approximation) by three.
  bits = bits / 3 + 0x2A9F7893782DA1CEULL;
  double y;
  std::memcpy(&y, &bits, sizeof y);
  for (int k = 0; k < 3; ++k) {
    const double y3 = y * y * y;
    y *= (y3 + 2.0 * x) / (2.0 * y3 + x);
  }
  return y;
}

}  // namespace clod
