#include "solver/time_step.hpp"

#include <cmath>

namespace clod {

double rayleigh_time(double radius, double density, double shear_modulus, double poisson) {
  return M_PI * radius * std::sqrt(density / shear_modulus) / (0.1631 * poisson + 0.8766);
}

double hertz_contact_time(double m_eff, double r_eff, double e_star, double speed) {
  // 2 x 1.4716: twice the time to maximum overlap, from integrating m* x'' = -4/3 E* sqrt(R*)
  // x^1.5.
  return 2.0 * 1.4716 * std::pow(15.0 * m_eff / (16.0 * e_star * std::sqrt(r_eff)), 0.4) *
         std::pow(speed, -0.2);
}

}  // namespace clod
