#include "doe/levels.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <sstream>

#include "doe/error.hpp"

namespace clod::doe {
namespace {

std::string trim(std::string_view s) {
  std::size_t b = 0;
  std::size_t e = s.size();
  while (b < e && std::isspace(static_cast<unsigned char>(s[b]))) ++b;
  while (e > b && std::isspace(static_cast<unsigned char>(s[e - 1]))) --e;
  return std::string(s.substr(b, e - b));
}

double parse_number(const std::string& text, std::string_view item) {
  double value = 0.0;
  const char* first = text.data();
  const char* last = text.data() + text.size();
  auto [ptr, ec] = std::from_chars(first, last, value);
  if (text.empty() || ec != std::errc() || ptr != last || !std::isfinite(value)) {
    std::ostringstream msg;
    msg << "level definition '" << item << "': '" << text
        << "' is not a number; write name:low:high or name@centre:step";
    throw Error(msg.str());
  }
  return value;
}

std::vector<std::string> split(std::string_view s, char sep) {
  std::vector<std::string> out;
  std::size_t start = 0;
  for (std::size_t i = 0; i <= s.size(); ++i) {
    if (i == s.size() || s[i] == sep) {
      out.push_back(trim(s.substr(start, i - start)));
      start = i + 1;
    }
  }
  return out;
}

}  // namespace

FactorLevels FactorLevels::from_low_high(std::string name, double low, double high) {
  if (!(high != low)) {
    throw Error("factor '" + name + "': low and high levels must differ");
  }
  return FactorLevels{std::move(name), 0.5 * (low + high), 0.5 * (high - low)};
}

FactorLevels FactorLevels::from_centre_step(std::string name, double centre, double step) {
  if (!(step != 0.0)) throw Error("factor '" + name + "': the step must be non-zero");
  return FactorLevels{std::move(name), centre, step};
}

std::vector<FactorLevels> identity_levels(const std::vector<std::string>& names) {
  std::vector<FactorLevels> out;
  out.reserve(names.size());
  for (const auto& n : names) out.push_back(FactorLevels{n, 0.0, 1.0});
  return out;
}

std::vector<FactorLevels> parse_levels(std::string_view spec) {
  std::vector<FactorLevels> out;
  for (const auto& item : split(spec, ',')) {
    if (item.empty()) continue;
    const auto at = item.find('@');
    if (at != std::string::npos) {
      const std::string name = trim(std::string_view(item).substr(0, at));
      const auto parts = split(std::string_view(item).substr(at + 1), ':');
      if (name.empty() || parts.size() != 2) {
        throw Error("level definition '" + item + "': expected name@centre:step, e.g. X2@0.4:0.1");
      }
      out.push_back(FactorLevels::from_centre_step(name, parse_number(parts[0], item),
                                                   parse_number(parts[1], item)));
    } else {
      const auto parts = split(item, ':');
      if (parts.size() != 3 || parts[0].empty()) {
        throw Error("level definition '" + item + "': expected name:low:high, e.g. X2:0.3:0.5");
      }
      out.push_back(FactorLevels::from_low_high(parts[0], parse_number(parts[1], item),
                                                parse_number(parts[2], item)));
    }
  }
  return out;
}

std::vector<FactorLevels> levels_for(const std::vector<std::string>& names,
                                     const std::vector<FactorLevels>& given) {
  for (const auto& g : given) {
    bool found = false;
    for (const auto& n : names) found = found || (n == g.name);
    if (!found) {
      std::ostringstream msg;
      msg << "levels are given for '" << g.name << "', which is not one of the factors (";
      for (std::size_t i = 0; i < names.size(); ++i) msg << (i ? ", " : "") << names[i];
      msg << "); check the spelling";
      throw Error(msg.str());
    }
  }
  std::vector<FactorLevels> out = identity_levels(names);
  for (auto& l : out) {
    for (const auto& g : given) {
      if (g.name == l.name) l = g;
    }
  }
  return out;
}

FactorLevels infer_levels(std::string name, const Eigen::VectorXd& coded,
                          const Eigen::VectorXd& actual) {
  const Eigen::Index n = coded.size();
  if (n != actual.size() || n < 2) throw Error("factor '" + name + "': need two or more rows");
  const double mc = coded.mean();
  const double ma = actual.mean();
  const double sxx = (coded.array() - mc).square().sum();
  if (!(sxx > 0.0)) throw Error("factor '" + name + "': the coded column is constant");
  const double sxy = ((coded.array() - mc) * (actual.array() - ma)).sum();
  const double step = sxy / sxx;
  const double centre = ma - step * mc;
  const double scale = std::max(1.0, actual.cwiseAbs().maxCoeff());
  for (Eigen::Index i = 0; i < n; ++i) {
    if (std::fabs(centre + step * coded[i] - actual[i]) > 1e-6 * scale) {
      throw Error("factor '" + name + "': the actual column is not a linear function of the coded" +
                  " column (row " + std::to_string(i + 1) + "); give the levels explicitly");
    }
  }
  return FactorLevels::from_centre_step(std::move(name), centre, step);
}

Eigen::VectorXd to_actual(const std::vector<FactorLevels>& levels, const Eigen::VectorXd& coded) {
  if (static_cast<std::size_t>(coded.size()) != levels.size()) {
    throw Error("to_actual: number of levels differs from number of factors");
  }
  Eigen::VectorXd out(coded.size());
  for (Eigen::Index j = 0; j < coded.size(); ++j) out[j] = levels[j].to_actual(coded[j]);
  return out;
}

Eigen::MatrixXd to_actual(const std::vector<FactorLevels>& levels, const Eigen::MatrixXd& coded) {
  if (static_cast<std::size_t>(coded.cols()) != levels.size()) {
    throw Error("to_actual: number of levels differs from number of factor columns");
  }
  Eigen::MatrixXd out(coded.rows(), coded.cols());
  for (Eigen::Index j = 0; j < coded.cols(); ++j) {
    for (Eigen::Index i = 0; i < coded.rows(); ++i) out(i, j) = levels[j].to_actual(coded(i, j));
  }
  return out;
}

}  // namespace clod::doe
