#include "doe/factorial.hpp"

#include <algorithm>
#include <map>
#include <sstream>

#include "doe/error.hpp"

namespace clod::doe {
namespace {

constexpr int kMaxFactors = 20;

int letter_index(char c) {
  static const std::string letters = "ABCDEFGHJKLMNOPQRSTU";
  const auto pos = letters.find(c);
  return pos == std::string::npos ? -1 : static_cast<int>(pos);
}

// A generator "E=ABCD" as (added factor, bit mask of base factors).
struct Generator {
  int target;
  unsigned mask;
};

Generator parse_generator(const std::string& text, int k) {
  const auto eq = text.find('=');
  auto fail = [&](const std::string& why) {
    throw Error("fractional factorial: generator '" + text + "' " + why +
                "; write it as e.g. E=ABCD with factor letters A.." + factor_letter(k - 1) +
                " (no I)");
  };
  if (eq != 1) fail("is malformed");
  const int target = letter_index(text[0]);
  if (target < 0 || target >= k) fail("names an unknown factor");
  unsigned mask = 0;
  for (std::size_t i = 2; i < text.size(); ++i) {
    const int b = letter_index(text[i]);
    if (b < 0 || b >= k) fail("uses an unknown factor letter");
    if (b == target) fail("uses its own factor on the right-hand side");
    mask ^= 1u << b;
  }
  if (mask == 0) fail("has an empty right-hand side");
  return Generator{target, mask};
}

std::string word_of(unsigned mask) {
  std::string w;
  for (int i = 0; i < kMaxFactors; ++i) {
    if (mask & (1u << i)) w += factor_letter(i);
  }
  return w;
}

}  // namespace

std::string factor_letter(int i) {
  static const std::string letters = "ABCDEFGHJKLMNOPQRSTU";
  if (i < 0 || i >= static_cast<int>(letters.size())) {
    throw Error("factorial: at most 20 factors have letters");
  }
  return std::string(1, letters[static_cast<std::size_t>(i)]);
}

Design full_factorial(int k, const std::vector<std::string>& names) {
  if (k < 1 || k > kMaxFactors) throw Error("full factorial: need 1 to 20 factors");
  const int n = 1 << k;
  Eigen::MatrixXd coded(n, k);
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < k; ++j) coded(i, j) = ((i >> j) & 1) ? 1.0 : -1.0;
  }
  return make_design("full-factorial", factor_names_or_default(names, k), std::move(coded),
                     std::vector<PointType>(static_cast<std::size_t>(n), PointType::factorial));
}

std::vector<std::string> standard_generators(int k, int p) {
  if (p == 0) return {};
  if (p < 0 || k - p < 2) {
    std::ostringstream msg;
    msg << "fractional factorial 2^(" << k << "-" << p
        << "): the fraction must leave at least 2 base factors";
    throw Error(msg.str());
  }
  // Half fractions: the added factor is the product of all the others
  // (resolution k).
  if (p == 1) {
    std::string rhs;
    for (int i = 0; i < k - 1; ++i) rhs += factor_letter(i);
    return {factor_letter(k - 1) + "=" + rhs};
  }
  static const std::map<std::pair<int, int>, std::vector<std::string>> table{
      {{5, 2}, {"D=AB", "E=AC"}},
      {{6, 2}, {"E=ABC", "F=BCD"}},
      {{6, 3}, {"D=AB", "E=AC", "F=BC"}},
      {{7, 2}, {"F=ABCD", "G=ABDE"}},
      {{7, 3}, {"E=ABC", "F=BCD", "G=ACD"}},
      {{7, 4}, {"D=AB", "E=AC", "F=BC", "G=ABC"}},
      {{8, 2}, {"G=ABCD", "H=ABEF"}},
      {{8, 3}, {"F=ABC", "G=ABD", "H=BCDE"}},
      {{8, 4}, {"E=BCD", "F=ACD", "G=ABC", "H=ABD"}},
      {{9, 2}, {"H=ACDFG", "J=BCEFG"}},
      {{9, 3}, {"G=ABCD", "H=ACEF", "J=CDEF"}},
      {{9, 4}, {"F=BCDE", "G=ACDE", "H=ABDE", "J=ABCE"}},
      {{9, 5}, {"E=ABC", "F=BCD", "G=ACD", "H=ABD", "J=ABCD"}},
      {{10, 3}, {"H=ABCG", "J=BCDE", "K=ACDF"}},
      {{10, 4}, {"G=BCDF", "H=ACDF", "J=ABDE", "K=ABCE"}},
      {{10, 5}, {"F=ABCD", "G=ABCE", "H=ABDE", "J=ACDE", "K=BCDE"}},
      {{10, 6}, {"E=ABC", "F=BCD", "G=ACD", "H=ABD", "J=ABCD", "K=AB"}},
      {{11, 5}, {"G=CDE", "H=ABCD", "J=ABF", "K=BDEF", "L=ADEF"}},
      {{11, 6}, {"F=ABC", "G=BCD", "H=CDE", "J=ACD", "K=ADE", "L=BDE"}},
      {{11, 7}, {"E=ABC", "F=BCD", "G=ACD", "H=ABD", "J=ABCD", "K=AB", "L=AC"}},
  };
  const auto it = table.find({k, p});
  if (it == table.end()) {
    std::ostringstream msg;
    msg << "fractional factorial 2^(" << k << "-" << p
        << "): no standard generators are tabulated; give the generators explicitly "
        << "or choose another fraction";
    throw Error(msg.str());
  }
  return it->second;
}

Design fractional_factorial(int k, int p, const std::vector<std::string>& names) {
  if (p == 0) return full_factorial(k, names);
  Design d = fractional_factorial_with(k, standard_generators(k, p), names);
  return d;
}

Design fractional_factorial_with(int k, const std::vector<std::string>& generators,
                                 const std::vector<std::string>& names) {
  const int p = static_cast<int>(generators.size());
  if (k < 2 || k > kMaxFactors) throw Error("fractional factorial: need 2 to 20 factors");
  const int base = k - p;
  if (base < 2) throw Error("fractional factorial: the fraction must leave >= 2 base factors");
  std::vector<Generator> gens;
  for (const auto& g : generators) {
    gens.push_back(parse_generator(g, k));
    const Generator& last = gens.back();
    if (last.target < base) {
      throw Error("fractional factorial: generator '" + g + "' must define one of the last " +
                  std::to_string(p) + " factors (" + factor_letter(base) + ".." +
                  factor_letter(k - 1) + ")");
    }
    if (last.mask >> base) {
      throw Error("fractional factorial: generator '" + g + "' may use only the base factors A.." +
                  factor_letter(base - 1));
    }
  }
  for (std::size_t a = 0; a < gens.size(); ++a) {
    for (std::size_t b = a + 1; b < gens.size(); ++b) {
      if (gens[a].target == gens[b].target) {
        throw Error("fractional factorial: factor " + factor_letter(gens[a].target) +
                    " is generated twice");
      }
    }
  }
  const int n = 1 << base;
  Eigen::MatrixXd coded(n, k);
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < base; ++j) coded(i, j) = ((i >> j) & 1) ? 1.0 : -1.0;
    for (const auto& g : gens) {
      double v = 1.0;
      for (int j = 0; j < base; ++j) {
        if (g.mask & (1u << j)) v *= coded(i, j);
      }
      coded(i, g.target) = v;
    }
  }
  return make_design(p == 0 ? "full-factorial" : "fractional-factorial",
                     factor_names_or_default(names, k), std::move(coded),
                     std::vector<PointType>(static_cast<std::size_t>(n), PointType::factorial));
}

std::vector<std::string> defining_relation(int k, const std::vector<std::string>& generators) {
  std::vector<unsigned> words;
  for (const auto& g : generators) {
    const Generator gen = parse_generator(g, k);
    words.push_back(gen.mask | (1u << gen.target));
  }
  const std::size_t p = words.size();
  std::vector<std::string> out;
  for (unsigned subset = 1; subset < (1u << p); ++subset) {
    unsigned w = 0;
    for (std::size_t i = 0; i < p; ++i) {
      if (subset & (1u << i)) w ^= words[i];
    }
    out.push_back(word_of(w));
  }
  std::sort(out.begin(), out.end(), [](const std::string& a, const std::string& b) {
    return a.size() != b.size() ? a.size() < b.size() : a < b;
  });
  return out;
}

int resolution(int k, const std::vector<std::string>& generators) {
  const auto words = defining_relation(k, generators);
  if (words.empty()) return k + 1;
  return static_cast<int>(words.front().size());
}

}  // namespace clod::doe
