#include <array>

#include "harness.hpp"

namespace clod::fuzz {

std::span<const Target> targets() {
  static constexpr std::array<Target, 5> kTargets = {{
      {"scene", scene},
      {"stl", stl},
      {"particle_csv", particle_csv},
      {"checkpoint", checkpoint},
      {"doe_table", doe_table},
  }};
  return kTargets;
}

}  // namespace clod::fuzz
