#include "io/particle_csv.hpp"

#include <sstream>
#include <string>

#include "core/error.hpp"
#include "harness.hpp"

namespace clod::fuzz {

void particle_csv(std::string_view bytes) {
  std::istringstream in{std::string(bytes)};
  try {
    parse_particle_csv_last_time(in, "fuzz.csv");
  } catch (const InputError&) {
  }
}

}  // namespace clod::fuzz
