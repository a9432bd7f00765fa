#include "io/key_table.hpp"

#include <cstdio>
#include <cstdlib>

namespace clod::keys {

std::string format_number(double v) {
  if (v >= 1e300) return "∞";
  // The shortest %g text that reads back as v: 0.2, not 0.20000000000000001.
  char text[32];
  for (int digits = 1; digits <= 17; ++digits) {
    std::snprintf(text, sizeof text, "%.*g", digits, v);
    if (std::strtod(text, nullptr) == v) break;
  }
  return text;
}

std::string format_vec3(const Vec3& v) {
  return "[" + format_number(v.x) + ", " + format_number(v.y) + ", " + format_number(v.z) + "]";
}

std::string unknown_word(const std::string& what, const std::string& word,
                         const std::string& hint) {
  if (what.empty()) return "'" + word + "': use " + hint;
  return "unknown " + what + " '" + word + "'; use " + hint;
}

double read_number(const YamlReader& r, const char* key, KeyCheck check) {
  switch (check) {
    case KeyCheck::kPositive:
      return r.positive(key);
    case KeyCheck::kNonNegative:
      return r.non_negative(key, 0.0);
    case KeyCheck::kAny:
      break;
  }
  return r.number(key);
}

}  // namespace clod::keys
