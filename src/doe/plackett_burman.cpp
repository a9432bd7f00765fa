#include "doe/plackett_burman.hpp"

#include <sstream>

#include "doe/error.hpp"

namespace clod::doe {
namespace {

std::vector<int> parse_signs(const char* s) {
  std::vector<int> out;
  for (; *s; ++s) {
    if (*s == '+') out.push_back(1);
    if (*s == '-') out.push_back(-1);
  }
  return out;
}

}  // namespace

const std::vector<int>& plackett_burman_sizes() {
  static const std::vector<int> sizes{8, 12, 16, 20, 24};
  return sizes;
}

std::vector<int> plackett_burman_generator(int runs) {
  switch (runs) {
    case 8:
      return parse_signs("+++-+--");
    case 12:
      return parse_signs("++-+++---+-");
    case 16:
      return parse_signs("++++-+-++--+---");
    case 20:
      return parse_signs("++--++++-+-+----++-");
    case 24:
      return parse_signs("+++++-+-++--++--+-+----");
    default:
      break;
  }
  std::ostringstream msg;
  msg << "Plackett-Burman: no generator for " << runs << " runs; use 8, 12, 16, 20 or 24";
  throw Error(msg.str());
}

Design plackett_burman(int factors, int runs, const std::vector<std::string>& names) {
  if (factors < 1) throw Error("Plackett-Burman: need at least one factor");
  if (runs == 0) {
    for (int n : plackett_burman_sizes()) {
      if (n - 1 >= factors) {
        runs = n;
        break;
      }
    }
    if (runs == 0) {
      std::ostringstream msg;
      msg << "Plackett-Burman: " << factors << " factors need more than 24 runs; the largest "
          << "available design (24 runs) takes up to 23 factors";
      throw Error(msg.str());
    }
  }
  const std::vector<int> g = plackett_burman_generator(runs);
  const int m = runs - 1;
  if (factors > m) {
    std::ostringstream msg;
    msg << "Plackett-Burman: " << runs << " runs take at most " << m << " factors, not " << factors
        << "; choose more runs";
    throw Error(msg.str());
  }
  Eigen::MatrixXd coded(runs, factors);
  for (int r = 0; r < m; ++r) {
    for (int j = 0; j < factors; ++j)
      coded(r, j) = g[static_cast<std::size_t>(((j - r) % m + m) % m)];
  }
  coded.row(m).setConstant(-1.0);
  return make_design("plackett-burman", factor_names_or_default(names, factors), std::move(coded),
                     std::vector<PointType>(static_cast<std::size_t>(runs), PointType::factorial));
}

}  // namespace clod::doe
